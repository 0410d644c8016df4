// SPDX-License-Identifier: MIT
// decode.mjs FILE [KEY_HEX]: splits FILE's bytes into MAVLink packets with node-mavlink and prints
// them as JSON, field by field: {packets: [{msgid, seq, sysid, compid, fields, signature}], invalid,
// unknown}; signature: null for an unsigned packet, else {linkId, timestamp, matches}, where
// matches is node-mavlink's own check against KEY (MavLinkPacketSignature.matches; null without
// KEY).
import { readFileSync } from 'node:fs'
import { mavlink, subsetRegistry, toJson, fieldsOf } from './mavlink_lib.mjs'

const key = process.argv[3] ? Buffer.from(process.argv[3], 'hex') : null
const splitter = new mavlink.MavLinkPacketSplitter()
const parser = new mavlink.MavLinkPacketParser()
const packets = []
parser.on('data', (packet) => {
  const clazz = subsetRegistry[packet.header.msgid]
  const { msgid, seq, sysid, compid } = packet.header
  const fields = clazz ? fieldsOf(packet.protocol.data(packet.payload, clazz), clazz) : null
  const s = packet.signature
  const signature = s
    ? { linkId: s.linkId, timestamp: s.timestamp, matches: key ? s.matches(key) : null }
    : null
  packets.push({ msgid, seq, sysid, compid, fields, signature })
})
splitter.pipe(parser)
splitter.end(readFileSync(process.argv[2]))
parser.on('end', () => {
  const { invalidPackages: invalid, unknownPackagesCount: unknown } = splitter
  console.log(toJson({ packets, invalid, unknown }))
})
parser.resume()
