#!/usr/bin/env node
// Runs the Khronos glTF validator (npm gltf-validator, pinned in package.json) on one .gltf or
// .glb file, loading external buffers and images beside it. Prints one line
// "errors=N warnings=N infos=N hints=N" followed by every error and warning, and exits 0 only
// when there are no errors and no warnings (1 otherwise, 2 when the file cannot be validated).
"use strict";
const fs = require("fs");
const path = require("path");

let validator;
try {
    validator = require("gltf-validator");
} catch (e) {
    console.error("validate.js: gltf-validator is not installed; run .ci/install-deps " +
                  "(npm ci --prefix tests/gltf_validator)");
    process.exit(2);
}

const file = process.argv[2];
if (!file) {
    console.error("usage: validate.js FILE.gltf|FILE.glb");
    process.exit(2);
}
let bytes;
try {
    bytes = new Uint8Array(fs.readFileSync(file));
} catch (e) {
    console.error("validate.js: " + file + ": " + e.message);
    process.exit(2);
}

const options = {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
        const full = path.resolve(path.dirname(file), decodeURIComponent(uri));
        fs.readFile(full, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
    }),
};

validator.validateBytes(bytes, options).then((report) => {
    const i = report.issues;
    console.log(`errors=${i.numErrors} warnings=${i.numWarnings} infos=${i.numInfos} hints=${i.numHints}`);
    for (const m of i.messages) {
        if (m.severity <= 1) console.log(`${m.severity === 0 ? "error" : "warning"} ${m.code} ${m.pointer || ""}: ${m.message}`);
    }
    process.exit(i.numErrors === 0 && i.numWarnings === 0 ? 0 : 1);
}, (err) => {
    console.error("validate.js: " + file + ": " + err);
    process.exit(2);
});
