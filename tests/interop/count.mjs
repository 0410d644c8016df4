// SPDX-License-Identifier: MIT
// count.mjs FILE [--tlog]: the packets node-mavlink's splitter finds in FILE (a raw capture, or a
// tlog with an 8-byte timestamp before each packet), as JSON {valid, invalid, unknown}.
import { readFileSync } from 'node:fs'
import { mavlink, toJson } from './mavlink_lib.mjs'

const tlog = process.argv.includes('--tlog')
const splitter = tlog ? new mavlink.MavLinkTLogPacketSplitter() : new mavlink.MavLinkPacketSplitter()
splitter.on('data', () => {})
splitter.on('end', () => {
  const { validPackages: valid, invalidPackages: invalid, unknownPackagesCount: unknown } = splitter
  console.log(toJson({ valid, invalid, unknown }))
})
splitter.end(readFileSync(process.argv[2]))
