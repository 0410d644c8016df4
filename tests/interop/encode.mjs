// SPDX-License-Identifier: MIT
// encode.mjs IN.json OUT.bin: IN holds [{msgid, sysid, compid, seq, fields: {xml_name: value}}];
// writes each message as a MAVLink 2 frame serialised by node-mavlink (MavLinkProtocolV2).
import { readFileSync, writeFileSync } from 'node:fs'
import { mavlink, subsetRegistry } from './mavlink_lib.mjs'

function valueFor(field, value) {
  return field.type.startsWith('uint64') || field.type.startsWith('int64') ? BigInt(value) : value
}

const frames = JSON.parse(readFileSync(process.argv[2], 'utf8')).map((m) => {
  const clazz = subsetRegistry[m.msgid]
  const data = new clazz()
  for (const f of clazz.FIELDS) data[f.name] = valueFor(f, m.fields[f.source])
  return new mavlink.MavLinkProtocolV2(m.sysid, m.compid).serialize(data, m.seq)
})
writeFileSync(process.argv[3], Buffer.concat(frames))
