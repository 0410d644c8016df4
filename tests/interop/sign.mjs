// SPDX-License-Identifier: MIT
// sign.mjs IN.json OUT.bin: IN holds {key: HEX} or {passphrase: TEXT} (the key node-mavlink derives,
// MavLinkPacketSignature.key) and frames: [{msgid, sysid, compid, seq, linkId, timestampMs,
// fields}]; writes each as a MAVLink 2 frame signed by node-mavlink (incompat flag 0x01, then
// MavLinkProtocolV2.sign with the link id and the timestamp in ms since 1970, as sendSigned does).
// Prints {key: HEX}, the key it signed with.
import { readFileSync, writeFileSync } from 'node:fs'
import { mavlink, serializeV2, toJson } from './mavlink_lib.mjs'

const input = JSON.parse(readFileSync(process.argv[2], 'utf8'))
const key = input.passphrase !== undefined
  ? mavlink.MavLinkPacketSignature.key(input.passphrase)
  : Buffer.from(input.key, 'hex')
const protocol = new mavlink.MavLinkProtocolV2()
const frames = input.frames.map((m) =>
  protocol.sign(serializeV2(m, mavlink.MavLinkProtocolV2.IFLAG_SIGNED), m.linkId, key, m.timestampMs))
writeFileSync(process.argv[3], Buffer.concat(frames))
console.log(toJson({ key: key.toString('hex') }))
