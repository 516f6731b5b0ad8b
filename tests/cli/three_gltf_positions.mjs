// Prints the world position of every bone of a glTF file's skin as three.js's
// GLTFLoader reads it and its AnimationMixer plays the first animation: for
// each time given, one "name x y z" line a bone, in the skin's joint order.
//   node three_gltf_positions.mjs THREE_DIR FILE.glb|FILE.gltf SECONDS...
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';
const [threeDir, file, ...times] = process.argv.slice(2);
// three.js reads a .gltf's data: URIs with fetch and reports progress with the
// browser's ProgressEvent, which node lacks.
globalThis.ProgressEvent ??= class extends Event {
    constructor(type, init = {}) {
        super(type);
        Object.assign(this, init);
    }
};
const three = join(threeDir, 'node_modules', 'three');
const THREE = await import(pathToFileURL(join(three, 'build', 'three.module.js')).href);
const { GLTFLoader } = await import(
    pathToFileURL(join(three, 'examples', 'jsm', 'loaders', 'GLTFLoader.js')).href);
const bytes = readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) =>
    new GLTFLoader().parse(buffer, '', resolve, reject));
let skinned = null;
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) skinned = o; });
if (!skinned) throw new Error('no skinned mesh');
if (gltf.animations.length !== 1) throw new Error(`${gltf.animations.length} animations`);
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(gltf.animations[0]);
action.setLoop(THREE.LoopOnce);  // Hold the last key at the end, not wrap to the first.
action.clampWhenFinished = true;
action.play();
const p = new THREE.Vector3();
for (const t of times) {
    action.reset();  // A finished LoopOnce action would not play again.
    mixer.setTime(Number(t));
    gltf.scene.updateMatrixWorld(true);
    for (const bone of skinned.skeleton.bones) {
        p.setFromMatrixPosition(bone.matrixWorld);
        console.log(`${bone.name} ${p.x} ${p.y} ${p.z}`);
    }
}
