// validate.mjs TOOLS FILE...: the Khronos glTF-Validator (installed under TOOLS/node_modules) on
// each file, external buffers and images read from beside it. Prints each file's counts and its
// errors and warnings; exits 1 when any file has an error or a warning.
import fs from 'fs';
import path from 'path';
import { createRequire } from 'module';

const [tools, ...files] = process.argv.slice(2);
const validator = createRequire(path.resolve(tools) + '/')('gltf-validator');

let bad = 0;
for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
        uri: file,
        externalResourceFunction: (uri) =>
            Promise.resolve(new Uint8Array(fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(uri))))),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints ` +
                `(glTF-Validator ${report.validatorVersion})`);
    for (const m of i.messages)
        if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
    if (i.numErrors || i.numWarnings) bad++;
}
process.exit(bad ? 1 : 0);
