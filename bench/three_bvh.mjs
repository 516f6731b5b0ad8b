// three.js's BVHLoader, timed as a web viewer uses it: parse(text) of text
// already in memory, and separately the file read (readFileSync) plus the
// parse. bench/run.sh runs it with Debian's node and three@0.160.0 from
// scripts/three.sh's cache. Prints JSON: per file, every run's milliseconds
// of each, in run order (the first is the cold one, before the JIT has
// warmed up), and the parse's CPU milliseconds (process.cpuUsage: every
// thread of the process, V8's compiler and garbage collector threads too).
//   node three_bvh.mjs THREE_DIR RUNS FILE...
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';

const [threeDir, runsText, ...files] = process.argv.slice(2);
const runs = Number(runsText);
const three = join(threeDir, 'node_modules', 'three');
const { BVHLoader } = await import(
    pathToFileURL(join(three, 'examples', 'jsm', 'loaders', 'BVHLoader.js')).href);

// Keeps each result reachable until the next, so the parse cannot be dropped.
let kept = null;
const result = { version: (await import(
    pathToFileURL(join(three, 'build', 'three.module.js')).href)).REVISION, files: {} };
for (const file of files) {
    const text = readFileSync(file, 'utf8');
    const parse = [], parseCpu = [], readAndParse = [];
    // Alternated, so that a slow spell of the machine falls on both.
    for (let i = 0; i < runs; ++i) {
        let t = performance.now();
        const cpu = process.cpuUsage();
        kept = new BVHLoader().parse(text);
        parse.push(performance.now() - t);
        const used = process.cpuUsage(cpu);
        parseCpu.push((used.user + used.system) / 1000);
        t = performance.now();
        kept = new BVHLoader().parse(readFileSync(file, 'utf8'));
        readAndParse.push(performance.now() - t);
    }
    if (kept.clip.tracks.length === 0) {
        throw new Error(`${file}: no tracks`);
    }
    result.files[file] = { parse_ms: parse, parse_cpu_ms: parseCpu, read_and_parse_ms: readAndParse };
}
console.log(JSON.stringify(result));
