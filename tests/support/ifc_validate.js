// Loads an IFC file with web-ifc (That Open Company's IFC engine, the one browsers and many BIM
// viewers use) and prints one JSON object on stdout, everything read through web-ifc:
//   schema         the file's schema as web-ifc reads it ("IFC4")
//   counts         instances per entity name (all entity types in the file)
//   elements       per IfcPlate, IfcMember and IfcBuildingElementProxy: express_id, entity,
//                  global_id, name, tag, predefined_type, type_name (IfcRelDefinesByType),
//                  property_sets {Pset name: {property: value}} (IfcRelDefinesByProperties;
//                  quantity sets too), groups (IfcRelAssignsToGroup), triangles (of the
//                  tessellated body), colour ([r, g, b, a] of its first styled geometry, null
//                  without a style) and world_min / world_max: the bounding box of its
//                  triangles' vertices in the file's Z-up frame (web-ifc's Y-up output turned back).
//   storey_elements  how many elements IfcRelContainedInSpatialStructure puts in storeys
// Usage: node tests/support/ifc_validate.js FILE.ifc
'use strict';
const fs = require('fs');
const WebIFC = require('/usr/local/lib/tessella-web-ifc/node_modules/web-ifc/web-ifc-api-node.js');

const file = process.argv[2];

const value = (attribute) => (attribute === null || attribute === undefined ? null
  : (typeof attribute === 'object' && 'value' in attribute ? attribute.value : attribute));
const ids = (list) => (list || []).map((item) => item.value);

async function main() {
  const api = new WebIFC.IfcAPI();
  await api.Init();
  api.SetLogLevel(WebIFC.LogLevel ? WebIFC.LogLevel.LOG_LEVEL_ERROR : 4);
  const model = api.OpenModel(new Uint8Array(fs.readFileSync(file)), { COORDINATE_TO_ORIGIN: false });
  const schema = api.GetModelSchema(model);

  const counts = {};
  const all = api.GetAllLines(model);
  for (let i = 0; i < all.size(); ++i) {
    const name = api.GetNameFromTypeCode(api.GetLineType(model, all.get(i)));
    counts[name] = (counts[name] || 0) + 1;
  }
  const lines = (type) => {
    const v = api.GetLineIDsWithType(model, type, false);
    const out = [];
    for (let i = 0; i < v.size(); ++i) out.push(v.get(i));
    return out;
  };

  const elements = {};
  for (const [type, entity] of [[WebIFC.IFCPLATE, 'IfcPlate'], [WebIFC.IFCMEMBER, 'IfcMember'],
    [WebIFC.IFCBUILDINGELEMENTPROXY, 'IfcBuildingElementProxy']]) {
    for (const id of lines(type)) {
      const line = api.GetLine(model, id);
      elements[id] = { express_id: id, entity, global_id: value(line.GlobalId), name: value(line.Name),
        tag: value(line.Tag), predefined_type: value(line.PredefinedType), object_type: value(line.ObjectType),
        type_name: null, property_sets: {}, groups: [], triangles: 0, colour: null, world_min: null, world_max: null };
    }
  }
  for (const id of lines(WebIFC.IFCRELDEFINESBYTYPE)) {
    const rel = api.GetLine(model, id);
    const type = api.GetLine(model, rel.RelatingType.value);
    for (const e of ids(rel.RelatedObjects)) if (elements[e]) elements[e].type_name = value(type.Name);
  }
  const definitionCache = {};
  const readDefinition = (defId) => {
    if (definitionCache[defId]) return definitionCache[defId];
    const def = api.GetLine(model, defId);
    const values = {};
    for (const p of ids(def.HasProperties)) {
      const prop = api.GetLine(model, p);
      values[value(prop.Name)] = value(prop.NominalValue);
    }
    for (const q of ids(def.Quantities)) {
      const quantity = api.GetLine(model, q);
      const v = ['LengthValue', 'AreaValue', 'VolumeValue', 'WeightValue', 'CountValue']
        .map((k) => quantity[k]).find((x) => x !== undefined && x !== null);
      values[value(quantity.Name)] = value(v);
    }
    definitionCache[defId] = { name: value(def.Name), values };
    return definitionCache[defId];
  };
  for (const id of lines(WebIFC.IFCRELDEFINESBYPROPERTIES)) {
    const rel = api.GetLine(model, id);
    const def = readDefinition(rel.RelatingPropertyDefinition.value);
    for (const e of ids(rel.RelatedObjects)) if (elements[e]) elements[e].property_sets[def.name] = def.values;
  }
  for (const id of lines(WebIFC.IFCRELASSIGNSTOGROUP)) {
    const rel = api.GetLine(model, id);
    const group = api.GetLine(model, rel.RelatingGroup.value);
    for (const e of ids(rel.RelatedObjects)) if (elements[e]) elements[e].groups.push(value(group.Name));
  }
  let storeyElements = 0;
  for (const id of lines(WebIFC.IFCRELCONTAINEDINSPATIALSTRUCTURE)) {
    const rel = api.GetLine(model, id);
    if (api.GetLineType(model, rel.RelatingStructure.value) === WebIFC.IFCBUILDINGSTOREY)
      storeyElements += ids(rel.RelatedElements).length;
  }

  api.StreamAllMeshes(model, (mesh) => {
    const element = elements[mesh.expressID];
    if (!element) return;
    for (let g = 0; g < mesh.geometries.size(); ++g) {
      const placed = mesh.geometries.get(g);
      if (placed.hasColor && !element.colour)
        element.colour = [placed.color.x, placed.color.y, placed.color.z, placed.color.w];
      const geometry = api.GetGeometry(model, placed.geometryExpressID);
      const vertices = api.GetVertexArray(geometry.GetVertexData(), geometry.GetVertexDataSize());
      const indices = api.GetIndexArray(geometry.GetIndexData(), geometry.GetIndexDataSize());
      const m = placed.flatTransformation;  // column-major 4×4, into web-ifc's Y-up world
      element.triangles += indices.length / 3;
      for (const index of indices) {
        const [x, y, z] = [vertices[6 * index], vertices[6 * index + 1], vertices[6 * index + 2]];
        const w = [0, 1, 2].map((r) => m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]);
        const source = [w[0], -w[2], w[1]];  // web-ifc turns Z up into Y up: (x, y, z) → (x, z, −y)
        element.world_min = element.world_min ? element.world_min.map((v, c) => Math.min(v, source[c])) : source;
        element.world_max = element.world_max ? element.world_max.map((v, c) => Math.max(v, source[c])) : source;
      }
      geometry.delete();
    }
  });
  api.CloseModel(model);
  process.stdout.write(JSON.stringify({ schema, counts, elements: Object.values(elements),
    storey_elements: storeyElements }));
}

main().catch((error) => {
  process.stderr.write(String(error && error.stack ? error.stack : error) + '\n');
  process.exit(3);
});
