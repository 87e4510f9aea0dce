// Runs the Khronos glTF Validator (npm package gltf-validator) on every file named on the
// command line and fails when any has an error or a warning. Infos and hints are printed
// but allowed. Usage: node validate_gltf.cjs VALIDATOR_DIR FILE...
'use strict';
const fs = require('fs');
const path = require('path');

const [validatorDir, ...files] = process.argv.slice(2);
const validator = require(path.resolve(validatorDir, 'node_modules', 'gltf-validator'));

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 50,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        try {
          resolve(new Uint8Array(fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(uri)))));
        } catch (e) {
          reject(e.toString());
        }
      }),
  });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints` +
              ` (${report.info ? report.info.totalVertexCount : '?'} vertices)`);
  for (const m of i.messages) console.log(`  ${['error', 'warning', 'info', 'hint'][m.severity]}: ${m.code} ${m.pointer || ''}: ${m.message}`);
  return i.numErrors + i.numWarnings;
}

(async () => {
  if (files.length === 0) {
    console.error('validate_gltf: no files');
    process.exit(2);
  }
  let bad = 0;
  for (const f of files) bad += (await validate(f)) > 0 ? 1 : 0;
  console.log(`validated ${files.length} files: ${bad} with errors or warnings`);
  process.exit(bad ? 1 : 0);
})().catch((e) => {
  console.error(e);
  process.exit(2);
});
