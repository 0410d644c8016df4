// SPDX-License-Identifier: MIT
// encode.mjs IN.json OUT.bin: IN holds [{msgid, sysid, compid, seq, fields: {xml_name: value}}];
// writes each message as a MAVLink 2 frame serialised by node-mavlink (MavLinkProtocolV2).
import { readFileSync, writeFileSync } from 'node:fs'
import { serializeV2 } from './mavlink_lib.mjs'

const frames = JSON.parse(readFileSync(process.argv[2], 'utf8')).map((m) => serializeV2(m))
writeFileSync(process.argv[3], Buffer.concat(frames))
