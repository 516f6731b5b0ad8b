// Prints the world position of every joint of a BVH file's first frame as
// three.js's BVHLoader reads it, one "x y z" line a joint in file order.
//   node three_positions.mjs THREE_DIR FILE.bvh
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';
const [threeDir, file] = process.argv.slice(2);
const three = join(threeDir, 'node_modules', 'three');
const THREE = await import(pathToFileURL(join(three, 'build', 'three.module.js')).href);
const { BVHLoader } = await import(
    pathToFileURL(join(three, 'examples', 'jsm', 'loaders', 'BVHLoader.js')).href);
const result = new BVHLoader().parse(readFileSync(file, 'utf8'));
const root = result.skeleton.bones[0];
const mixer = new THREE.AnimationMixer(root);
mixer.clipAction(result.clip).play();
mixer.update(0);
root.updateMatrixWorld(true);
const p = new THREE.Vector3();
for (const bone of result.skeleton.bones) {
    p.setFromMatrixPosition(bone.matrixWorld);
    console.log(`${p.x} ${p.y} ${p.z}`);
}
