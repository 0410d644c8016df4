// SPDX-License-Identifier: MIT
// decode.mjs FILE: splits FILE's bytes into MAVLink packets with node-mavlink and prints them as
// JSON, field by field: {packets: [{msgid, seq, sysid, compid, fields}], invalid, unknown}.
import { readFileSync } from 'node:fs'
import { mavlink, subsetRegistry, toJson, fieldsOf } from './mavlink_lib.mjs'

const splitter = new mavlink.MavLinkPacketSplitter()
const parser = new mavlink.MavLinkPacketParser()
const packets = []
parser.on('data', (packet) => {
  const clazz = subsetRegistry[packet.header.msgid]
  const { msgid, seq, sysid, compid } = packet.header
  const fields = clazz ? fieldsOf(packet.protocol.data(packet.payload, clazz), clazz) : null
  packets.push({ msgid, seq, sysid, compid, fields })
})
splitter.pipe(parser)
splitter.end(readFileSync(process.argv[2]))
parser.on('end', () => {
  const { invalidPackages: invalid, unknownPackagesCount: unknown } = splitter
  console.log(toJson({ packets, invalid, unknown }))
})
parser.resume()
