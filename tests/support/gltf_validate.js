// Validates a .glb with the Khronos glTF-Validator and prints one JSON object on stdout:
//   report           the validator's report (issues.numErrors, numWarnings, numInfos, messages …)
//   gltf             the JSON chunk as parsed
//   world_positions  for every node with a mesh: its mesh's POSITION vertices moved through the
//                    node hierarchy (metres, glTF's +Y-up world frame), keyed by node index
//   instance_world_positions  the same per EXT_mesh_gpu_instancing instance
//   accessors        requested accessor data: node gltf_validate.js file.glb [accessor …]
// Usage: node tests/support/gltf_validate.js FILE.glb [ACCESSOR_INDEX …]
'use strict';
const fs = require('fs');
const validator = require('/usr/local/lib/tessella-node/node_modules/gltf-validator');

const file = process.argv[2];
const wanted = process.argv.slice(3).map(Number);
const bytes = new Uint8Array(fs.readFileSync(file));

function parseGlb(data) {
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) throw new Error('not a GLB');
  let offset = 12, json = null, bin = null;
  while (offset < data.byteLength) {
    const length = view.getUint32(offset, true), type = view.getUint32(offset + 4, true);
    const chunk = data.subarray(offset + 8, offset + 8 + length);
    if (type === 0x4e4f534a) json = JSON.parse(Buffer.from(chunk).toString('utf8'));
    if (type === 0x004e4942) bin = chunk;
    offset += 8 + length;
  }
  return { json, bin };
}

function accessorData(gltf, bin, index) {
  const accessor = gltf.accessors[index];
  const view = gltf.bufferViews[accessor.bufferView];
  const components = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[accessor.type];
  const start = (view.byteOffset || 0) + (accessor.byteOffset || 0);
  const dv = new DataView(bin.buffer, bin.byteOffset + start);
  const size = { 5126: 4, 5125: 4, 5123: 2, 5121: 1 }[accessor.componentType];
  const stride = view.byteStride || components * size;
  const out = [];
  for (let i = 0; i < accessor.count; ++i) {
    const element = [];
    for (let c = 0; c < components; ++c) {
      const at = i * stride + c * size;
      switch (accessor.componentType) {
        case 5126: element.push(dv.getFloat32(at, true)); break;
        case 5125: element.push(dv.getUint32(at, true)); break;
        case 5123: element.push(dv.getUint16(at, true)); break;
        default: element.push(dv.getUint8(at));
      }
    }
    out.push(element);
  }
  return out;
}

// 4×4 column-major matrices as in glTF.
function compose(t, q, s) {
  const [x, y, z, w] = q || [0, 0, 0, 1];
  const [sx, sy, sz] = s || [1, 1, 1];
  const [tx, ty, tz] = t || [0, 0, 0];
  return [
    (1 - 2 * (y * y + z * z)) * sx, 2 * (x * y + z * w) * sx, 2 * (x * z - y * w) * sx, 0,
    2 * (x * y - z * w) * sy, (1 - 2 * (x * x + z * z)) * sy, 2 * (y * z + x * w) * sy, 0,
    2 * (x * z + y * w) * sz, 2 * (y * z - x * w) * sz, (1 - 2 * (x * x + y * y)) * sz, 0,
    tx, ty, tz, 1];
}
function multiply(a, b) {
  const m = new Array(16).fill(0);
  for (let c = 0; c < 4; ++c)
    for (let r = 0; r < 4; ++r)
      for (let k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}
function apply(m, p) {
  return [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
}
function local(node) {
  return node.matrix ? node.matrix : compose(node.translation, node.rotation, node.scale);
}

validator.validateBytes(bytes, { uri: file, maxIssues: 0, format: 'glb' })
  .then((report) => {
    const { json: gltf, bin } = parseGlb(bytes);
    const world = {}, instances = {}, accessors = {};
    const visit = (index, parent) => {
      const node = gltf.nodes[index];
      const m = multiply(parent, local(node));
      if (node.mesh !== undefined) {
        const positions = accessorData(gltf, bin, gltf.meshes[node.mesh].primitives[0].attributes.POSITION);
        world[index] = positions.map((p) => apply(m, p));
        const ext = node.extensions && node.extensions.EXT_mesh_gpu_instancing;
        if (ext) {
          const t = accessorData(gltf, bin, ext.attributes.TRANSLATION);
          const r = accessorData(gltf, bin, ext.attributes.ROTATION);
          instances[index] = t.map((ti, i) => {
            const mi = multiply(m, compose(ti, r[i], null));
            return positions.map((p) => apply(mi, p));
          });
        }
      }
      (node.children || []).forEach((child) => visit(child, m));
    };
    const identity = compose(null, null, null);
    (gltf.scenes || []).forEach((scene) => scene.nodes.forEach((n) => visit(n, identity)));
    wanted.forEach((a) => { accessors[a] = accessorData(gltf, bin, a); });
    process.stdout.write(JSON.stringify({ report, gltf, world_positions: world,
      instance_world_positions: instances, accessors }));
  })
  .catch((error) => {
    process.stderr.write(String(error) + '\n');
    process.exit(3);
  });
