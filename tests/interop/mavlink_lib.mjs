// SPDX-License-Identifier: MIT
// Loads node-mavlink from the build's node folder (BULLDOZER_NODE_DIR, where scripts/install-deps.sh
// installs it from this folder's lockfile) and holds what the interop scripts share.
import { createRequire } from 'node:module'
import { join } from 'node:path'

const nodeDir = process.env.BULLDOZER_NODE_DIR
if (!nodeDir) {
  console.error('BULLDOZER_NODE_DIR is not set')
  process.exit(3)
}
const require = createRequire(join(nodeDir, 'package.json'))

export const mavlink = require('node-mavlink')
export const mappings = require('mavlink-mappings')
// The dialects that define the codec's subset.
export const subsetRegistry = { ...mavlink.minimal.REGISTRY, ...mavlink.common.REGISTRY }

// JSON with 64-bit integers as decimal strings (JSON numbers cannot hold them exactly).
export function toJson(value) {
  return JSON.stringify(value, (key, v) => (typeof v === 'bigint' ? v.toString() : v))
}

// A message's fields keyed by their XML names (node-mavlink's members are camelCase or _param1).
export function fieldsOf(data, clazz) {
  const fields = {}
  for (const f of clazz.FIELDS) fields[f.source] = data[f.name]
  return fields
}

function valueFor(field, value) {
  return field.type.startsWith('uint64') || field.type.startsWith('int64') ? BigInt(value) : value
}

// One message {msgid, sysid, compid, seq, fields: {xml_name: value}} as a MAVLink 2 frame
// serialised by node-mavlink (MavLinkProtocolV2, with these incompatibility flags).
export function serializeV2(m, incompatibilityFlags = 0) {
  const clazz = subsetRegistry[m.msgid]
  const data = new clazz()
  for (const f of clazz.FIELDS) data[f.name] = valueFor(f, m.fields[f.source])
  return new mavlink.MavLinkProtocolV2(m.sysid, m.compid, incompatibilityFlags).serialize(data, m.seq)
}
