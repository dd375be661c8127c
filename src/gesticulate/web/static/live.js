// The live page: the microphone's audio to the server over a WebSocket (web/live.py says the protocol),
// the motion that comes back on the glb avatar, and how long after its audio each frame arrived.
import { Color, DirectionalLight, GLTFLoader, HemisphereLight, PerspectiveCamera, Scene, SRGBColorSpace,
         WebGLRenderer } from "./vendor/three.js";

const CHUNK_S = 0.1; // audio is sent in 100 ms messages
const $ = (id) => document.getElementById(id);
// what the page has done, for people and for the browser test (tests/js/live_page.mjs)
const live = (window.gesticulateLive = { state: "loading", frames: 0, latencies: [], errors: [], boneTurn: 0,
                                         weightSpread: 0, ended: null });

function fail(message) {
  live.errors.push(message);
  $("status").textContent = message;
  $("status").className = "error";
}

// --- the avatar -------------------------------------------------------------------------------------------
const view = $("view");
const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = SRGBColorSpace;
view.appendChild(renderer.domElement);
const scene = new Scene();
scene.background = new Color(0xe4e4e7);
scene.add(new HemisphereLight(0xffffff, 0x888888, 2.0));
const sun = new DirectionalLight(0xffffff, 1.5);
sun.position.set(1, 2, 3);
scene.add(sun);
const camera = new PerspectiveCamera(30, 1, 0.05, 50);
let bones = null, root = null, face = null;

function resize() {
  const { clientWidth: w, clientHeight: h } = view;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  renderer.render(scene, camera);
}
window.addEventListener("resize", resize);

function follow({ x, y, z }) { // the camera keeps the root where the videos keep it
  const [ex, ey, ez] = info.camera.eye_from_root, [tx, ty, tz] = info.camera.target_from_root;
  camera.position.set(x + ex, y + ey, z + ez);
  camera.lookAt(x + tx, y + ty, z + tz);
}

function apply(frame) {
  root.position.fromArray(frame.root);
  follow(root.position);
  frame.rotations.forEach((q, i) => bones[i].quaternion.fromArray(q));
  frame.weights.forEach((w, i) => { face.morphTargetInfluences[i] = w; });
}

// --- the motion as it arrives ---------------------------------------------------------------------------
const frames = new Map(); // frame index -> {root, rotations, weights}
let newest = -1, playhead = 0, lastTime = null, first = null;
const spoken = []; // [samples sent so far, when the last of them was captured] per audio block
let rate = 48000, fps = 30;

function capturedAt(samples) {
  while (spoken.length > 1 && spoken[0][0] < samples) spoken.shift(); // frames come in order
  return spoken.length ? spoken[0][1] : performance.now();
}

function received(message, now) {
  message.root.forEach((r, i) => {
    const f = message.start + i;
    const frame = { root: r, rotations: message.rotations[i], weights: message.weights[i] };
    frames.set(f, frame);
    live.latencies.push((now - capturedAt(Math.ceil(((f + 1) * rate) / fps))) / 1000);
    if (first === null) first = frame;
    live.boneTurn = Math.max(live.boneTurn, ...frame.rotations.map((q, j) =>
      1 - Math.abs(q.reduce((s, v, k) => s + v * first.rotations[j][k], 0))));
    live.weightSpread = Math.max(live.weightSpread, ...frame.weights.map((w, j) => Math.abs(w - first.weights[j])));
    newest = f;
  });
  live.frames = newest + 1;
  const recent = live.latencies.slice(-300).slice().sort((a, b) => a - b);
  const at = (p) => recent[Math.min(recent.length - 1, Math.floor(p * recent.length))];
  $("latency").textContent = ` · ${live.frames} frames · each arrived ${at(0.5).toFixed(2)} s after its audio was ` +
    `spoken (median of the last 10 s), ${at(0.95).toFixed(2)} s at the 95th percentile`;
}

let drawn = null; // the frame on screen: the view is drawn again only when another is due (at most 30 a second)
function animate(time) {
  requestAnimationFrame(animate);
  if (bones && newest >= 0) {
    playhead += lastTime === null ? 0 : ((time - lastTime) / 1000) * fps;
    playhead = Math.min(Math.max(playhead, newest - 9), newest); // at most 0.3 s behind the newest frame
    const frame = frames.get(Math.floor(playhead));
    if (frame && frame !== drawn) {
      apply(frame);
      renderer.render(scene, camera);
      drawn = frame;
    }
    for (const f of frames.keys()) if (f < playhead - fps) frames.delete(f);
  }
  lastTime = time;
}

// --- the microphone to the server -----------------------------------------------------------------------
let socket = null, audio = null, microphone = null, sendPending = () => {};

async function start() {
  $("start").disabled = true;
  spoken.length = 0; // a new conversation: its frames count from 0 again
  frames.clear();
  newest = -1; playhead = 0; first = null;
  live.latencies = []; live.frames = 0; live.ended = null;
  try {
    microphone = await navigator.mediaDevices.getUserMedia({ audio: { channelCount: 1, echoCancellation: true } });
  } catch (err) {
    $("start").disabled = false;
    return fail(`no microphone: ${err.message}`);
  }
  audio = new AudioContext();
  rate = audio.sampleRate;
  await audio.audioWorklet.addModule("live/static/microphone.js");
  const source = audio.createMediaStreamSource(microphone);
  const tap = new AudioWorkletNode(audio, "microphone", { numberOfOutputs: 0 });
  source.connect(tap);
  socket = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/live/ws`);
  socket.binaryType = "arraybuffer";
  const settings = { rate, every: Number($("every").value), steps: Number($("steps").value),
                     immediate: $("immediate").checked };
  if (settings.immediate) settings.delay = Number($("delay").value);
  if ($("person").value) settings.person = $("person").value;
  socket.onopen = () => socket.send(JSON.stringify(settings));
  socket.onclose = () => { if (live.state !== "ended") stop(); };
  let pending = [], pendingLength = 0, sent = 0, ready = false;
  sendPending = () => {
    const chunk = new Float32Array(pendingLength);
    let at = 0;
    for (const block of pending) { chunk.set(block, at); at += block.length; }
    if (pendingLength) socket.send(chunk.buffer);
    pending = []; pendingLength = 0;
  };
  tap.port.onmessage = ({ data }) => { // one render quantum (128 samples) of the microphone
    if (!ready) return;
    pending.push(data);
    pendingLength += data.length;
    sent += data.length;
    spoken.push([sent, performance.now()]);
    if (pendingLength >= CHUNK_S * rate) sendPending();
  };
  socket.onmessage = ({ data }) => {
    const now = performance.now();
    const message = JSON.parse(data);
    if (message.error) return fail(message.error);
    if (message.ready) {
      fps = message.ready.fps;
      ready = true;
      live.state = "streaming";
      $("status").textContent = "Listening: speak.";
      $("status").className = "";
      $("stop").disabled = false;
    } else if (message.end !== undefined) {
      live.state = "ended";
      live.ended = message.end;
      $("status").textContent = `Ended: ${message.end} frames of motion.`;
      socket.close();
    } else {
      received(message, now);
    }
  };
}

function stop() {
  $("stop").disabled = true;
  $("start").disabled = false;
  if (microphone) microphone.getTracks().forEach((t) => t.stop());
  if (audio) audio.close();
  microphone = audio = null;
  if (socket && socket.readyState === WebSocket.OPEN) {
    live.state = "ending";
    sendPending(); // the last few milliseconds of audio too
    socket.send("end"); // the server hands out the rest of the motion, then {"end": frames}
  }
}

// --- set up ---------------------------------------------------------------------------------------------
const info = await (await fetch("live/settings.json")).json();
const jointNames = info.joints;
camera.fov = info.camera.fov;
$("every").value = info.every;
$("steps").value = info.steps;
$("immediate").checked = info.immediate;
$("delay").value = info.delay;
$("every").max = info.max_every;
for (const name of info.people) $("person").add(new Option(name, name, false, name === info.default_person));
new GLTFLoader().load("live/avatar.glb", (gltf) => {
  scene.add(gltf.scene);
  bones = jointNames.map((name) => gltf.scene.getObjectByName(name));
  root = bones[0];
  gltf.scene.traverse((o) => { if (o.morphTargetInfluences) face = o; });
  if (bones.some((b) => !b) || !face) return fail("the avatar lacks joints or the face's morph targets");
  follow(root.position);
  renderer.render(scene, camera); // the avatar at rest
  live.state = "ready";
}, undefined, (err) => fail(`the avatar did not load: ${err.message ?? err}`));
resize();
requestAnimationFrame(animate);
$("start").onclick = start;
$("stop").onclick = stop;
