// Validates glTF assets with the Khronos glTF Validator and prints each
// report's counts as one line, "FILE: errors E warnings W infos I hints H",
// then every error and warning, one "SEVERITY CODE POINTER: MESSAGE" line each.
//   node gltf_validate.mjs VALIDATOR_DIR FILE.glb|FILE.gltf...
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { basename, join } from 'node:path';
const [validatorDir, ...files] = process.argv.slice(2);
const require = createRequire(join(validatorDir, 'package.json'));
const validator = require('gltf-validator');
for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
        uri: basename(file),
        maxIssues: 0,
        // A reference beside the file is an error: what we write is one file.
        externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
    });
    const issues = report.issues;
    console.log(`${file}: errors ${issues.numErrors} warnings ${issues.numWarnings} ` +
                `infos ${issues.numInfos} hints ${issues.numHints}`);
    const severity = ['error', 'warning', 'info', 'hint'];
    for (const m of issues.messages) {
        if (m.severity <= 1) {
            console.log(`${severity[m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
        }
    }
}
