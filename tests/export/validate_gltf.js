// Runs the Khronos glTF-Validator on a .glb/.gltf and fails unless it reports no errors and no
// warnings other than the allowed codes (default: UNUSED_OBJECT).
//   node validate_gltf.js FILE [--allow CODE,CODE] [--json REPORT.json]
// NODE_PATH must reach the gltf-validator npm package (tools/install-test-deps.sh installs it).
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const args = process.argv.slice(2);
const file = args[0];
let allowed = ['UNUSED_OBJECT'];
let jsonOut = null;
for (let i = 1; i < args.length; ++i) {
  if (args[i] === '--allow') allowed = allowed.concat(args[++i].split(','));
  else if (args[i] === '--json') jsonOut = args[++i];
}
const bytes = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri)),
  })
  .then((report) => {
    if (jsonOut) fs.writeFileSync(jsonOut, JSON.stringify(report, null, 2));
    const issues = report.issues;
    const bad = issues.messages.filter(
      (m) => m.severity === 0 || (m.severity === 1 && !allowed.includes(m.code)));
    const info = report.info || {};
    console.log(
      `${file}: validator ${report.validatorVersion}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
      `${issues.numInfos} infos, ${issues.numHints} hints; ${info.drawCallCount} draw calls, ` +
      `${info.totalVertexCount} vertices, ${info.totalTriangleCount} triangles, ${info.animationCount} animations, ` +
      `${info.materialCount} materials, skins ${info.hasSkins}, morphs ${info.hasMorphTargets}, textures ${info.hasTextures}`);
    for (const m of issues.messages) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer || ''}: ${m.message}`);
    process.exit(bad.length ? 1 : 0);
  })
  .catch((e) => {
    console.error(`${file}: validator failed: ${e}`);
    process.exit(2);
  });
