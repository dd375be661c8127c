// node web_page.mjs URL AUDIO SCREENSHOT.png OUT.json
// Drives the web app in Debian's chromium (playwright-core, no downloaded browser): uploads AUDIO,
// presses Generate, waits for the video, and reports whether it plays and for how long.
import { writeFileSync } from "node:fs";
import { chromium } from "playwright-core";

const [url, audio, screenshot, out] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--autoplay-policy=no-user-gesture-required", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 1100 } });
const errors = [];
page.on("pageerror", (e) => errors.push(String(e)));
await page.goto(url, { waitUntil: "networkidle" });
await page.locator("input[type=file]").first().setInputFiles(audio);
await page.getByRole("button", { name: "Generate" }).click();
const video = page.locator("#takes video");
await video.waitFor({ state: "attached", timeout: 600_000 });
await page.waitForFunction(() => {
  const v = document.querySelector("#takes video");
  return v && v.readyState >= 1 && Number.isFinite(v.duration);
}, null, { timeout: 120_000 });
const played = await video.evaluate(async (v) => {
  v.muted = true;
  await v.play();
  await new Promise((r) => setTimeout(r, 1500));
  return { duration: v.duration, currentTime: v.currentTime, paused: v.paused };
});
await page.waitForTimeout(6000); // the 3D viewer draws take 1's glb (5 MB) in software
await page.screenshot({ path: screenshot, fullPage: true });
writeFileSync(out, JSON.stringify({ ...played, errors }));
await browser.close();
