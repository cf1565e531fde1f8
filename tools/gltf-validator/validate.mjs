// Validates a .glb/.gltf file with the Khronos glTF validator and prints the report's
// issue counts as JSON. Exit code 0 when there are no errors, 1 otherwise.
import { readFile } from "node:fs/promises";
import validator from "gltf-validator";

const path = process.argv[2];
const bytes = new Uint8Array(await readFile(path));
const report = await validator.validateBytes(bytes, { maxIssues: 100 });
const issues = report.issues;
console.log(JSON.stringify({
  errors: issues.numErrors,
  warnings: issues.numWarnings,
  infos: issues.numInfos,
  messages: issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code}: ${m.message} (${m.pointer ?? ""})`),
}));
process.exit(issues.numErrors === 0 ? 0 : 1);
