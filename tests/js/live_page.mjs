// node live_page.mjs URL SPEECH.wav SECONDS SCREENSHOT.png OUT.json
// Drives the live page in Debian's chromium (playwright-core) with SPEECH.wav as its microphone (chromium's fake
// capture device plays the file): Start, SECONDS of streaming, Stop, then what the page measured.
import { writeFileSync } from "node:fs";
import { chromium } from "playwright-core";

const [url, speech, seconds, screenshot, out] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",
         `--use-file-for-fake-audio-capture=${speech}`, "--autoplay-policy=no-user-gesture-required",
         "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
});
const page = await browser.newPage({ viewport: { width: 900, height: 700 } });
const errors = [];
page.on("pageerror", (e) => errors.push(String(e)));
page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
await page.goto(url, { waitUntil: "networkidle" });
await page.waitForFunction(() => ["ready", "error"].includes(window.gesticulateLive?.state) ||
                                  window.gesticulateLive?.errors.length, null, { timeout: 60_000 });
// the avatar at rest, before any motion: the share of the view's pixels unlike the background's (the corner's)
await page.waitForTimeout(500);
const avatarShare = await page.evaluate(() => {
  const gl = document.querySelector("#view canvas").getContext("webgl2");
  const [w, h] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
  const pixels = new Uint8Array(4 * w * h);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  let unlike = 0;
  for (let i = 0; i < w * h; i++) {
    unlike += Math.abs(pixels[4 * i] - pixels[0]) + Math.abs(pixels[4 * i + 1] - pixels[1]) +
              Math.abs(pixels[4 * i + 2] - pixels[2]) > 30;
  }
  return unlike / (w * h);
});
await page.getByRole("button", { name: "Start" }).click();
await page.waitForFunction(() => window.gesticulateLive.state === "streaming" || window.gesticulateLive.errors.length,
                           null, { timeout: 60_000 });
await page.waitForTimeout(Number(seconds) * 1000);
await page.screenshot({ path: screenshot });
const streamed = await page.evaluate(() => window.gesticulateLive.frames);
await page.getByRole("button", { name: "Stop" }).click();
await page.waitForFunction(() => window.gesticulateLive.state === "ended" || window.gesticulateLive.errors.length,
                           null, { timeout: 120_000 });
const live = await page.evaluate(() => ({ ...window.gesticulateLive,
                                           shown: document.getElementById("latency").textContent }));
writeFileSync(out, JSON.stringify({ ...live, streamed, avatarShare, pageErrors: errors }));
await browser.close();
