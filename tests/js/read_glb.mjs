// node read_glb.mjs FILE.glb OUT.json SECONDS...
// Validates FILE with the Khronos glTF validator, loads it with three.js's GLTFLoader, plays its
// animation with an AnimationMixer and writes, at each time: every skinned mesh's posed vertices
// (morphs and skinning applied by three.js), the morph weights and the bones' local rotations.
import { readFileSync, writeFileSync } from "node:fs";
import validator from "gltf-validator";
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

const [file, out, ...times] = process.argv.slice(2);
const bytes = readFileSync(file);
const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 50 });

const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
const meshes = [];
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) meshes.push(o); });
const mixer = new THREE.AnimationMixer(gltf.scene);
mixer.clipAction(gltf.animations[0]).play();

const frames = times.map((t) => {
  mixer.setTime(Number(t));
  gltf.scene.updateMatrixWorld(true);
  const posed = {};
  const v = new THREE.Vector3();
  for (const mesh of meshes) {
    const count = mesh.geometry.attributes.position.count;
    const values = new Array(count * 3);
    for (let i = 0; i < count; i++) {
      mesh.getVertexPosition(i, v);
      v.applyMatrix4(mesh.matrixWorld);
      values[3 * i] = v.x; values[3 * i + 1] = v.y; values[3 * i + 2] = v.z;
    }
    posed[mesh.name] = { vertices: values, weights: mesh.morphTargetInfluences ? [...mesh.morphTargetInfluences] : [] };
  }
  const bones = {};
  gltf.scene.traverse((o) => { if (o.isBone) bones[o.name] = o.quaternion.toArray(); });
  return { time: Number(t), meshes: posed, bones };
});

const dictionaries = Object.fromEntries(meshes.map((m) => [m.name, m.morphTargetDictionary || {}]));
writeFileSync(out, JSON.stringify({
  validator: { errors: report.issues.numErrors, warnings: report.issues.numWarnings, messages: report.issues.messages },
  morphTargets: dictionaries, duration: gltf.animations[0].duration, frames,
}));
