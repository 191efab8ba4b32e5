// node validate.mjs FILE...
// Runs Khronos's glTF validator (npm gltf-validator, pinned in package-lock.json) on each file,
// loading buffers a .gltf refers to from beside it. Prints every message (errors, warnings,
// infos and hints) and exits 1 unless every file has zero errors and zero warnings; exits 2 on
// bad arguments or an unreadable file.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import * as validator from 'gltf-validator';

const kSeverity = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
  const bytes = new Uint8Array(await readFile(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // report everything
    writeTimestamp: false,
    externalResourceFunction: async (uri) => {
      // Only relative URIs beside the file: a posekit export never points elsewhere.
      const resolved = path.resolve(dir, decodeURIComponent(uri));
      return new Uint8Array(await readFile(resolved));
    },
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints (validator ${report.validatorVersion})`);
  for (const m of issues.messages) {
    console.log(`  ${kSeverity[m.severity] ?? m.severity}: ${m.code} at ${m.pointer ?? m.offset ?? '?'}: ${m.message}`);
  }
  return issues.numErrors === 0 && issues.numWarnings === 0;
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb...');
  process.exit(2);
}
let ok = true;
for (const file of files) {
  try {
    ok = (await validateFile(file)) && ok;
  } catch (e) {
    console.error(`${file}: cannot validate: ${e}`);
    process.exit(2);
  }
}
process.exit(ok ? 0 : 1);
