// three.js's GLTFLoader, timed as a web viewer uses it: parse(arrayBuffer)
// of a GLB already in memory, up to the callback with the scene and its
// AnimationClips (three.js keeps the keys as they are: no resampling). The
// glTF side of bench_gltf (bench/NOTES.md, "glTF load"), on the file that
// bench_gltf writes. Prints JSON: every run's wall and CPU milliseconds
// (process.cpuUsage: every thread, V8's compiler and collector too), in run
// order (the first is the cold one).
//   node three_gltf.mjs THREE_DIR RUNS FILE.glb
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';

const [threeDir, runsText, file] = process.argv.slice(2);
const runs = Number(runsText);
const three = join(threeDir, 'node_modules', 'three');
const THREE = await import(pathToFileURL(join(three, 'build', 'three.module.js')).href);
const { GLTFLoader } = await import(
    pathToFileURL(join(three, 'examples', 'jsm', 'loaders', 'GLTFLoader.js')).href);

const bytes = readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const parse = [], parseCpu = [];
let kept = null;  // Keeps each result reachable until the next.
for (let i = 0; i < runs; ++i) {
    const t = performance.now();
    const cpu = process.cpuUsage();
    kept = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
    parse.push(performance.now() - t);
    const used = process.cpuUsage(cpu);
    parseCpu.push((used.user + used.system) / 1000);
}
if (kept.animations.length !== 1) {
    throw new Error(`${file}: ${kept.animations.length} animations`);
}
console.log(JSON.stringify({ version: THREE.REVISION, file, parse_ms: parse, parse_cpu_ms: parseCpu }));
