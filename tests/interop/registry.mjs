// SPDX-License-Identifier: MIT
// Prints node-mavlink's registry as JSON: for every message of minimal.xml and common.xml its id,
// name, payload lengths and CRC_EXTRA ("magic number"), and the CRC_EXTRA of every message of
// every dialect it knows (the table its packet splitter checks CRCs with).
import { mappings, subsetRegistry, toJson } from './mavlink_lib.mjs'

const messages = Object.values(subsetRegistry).map((clazz) => ({
  id: clazz.MSG_ID,
  name: clazz.MSG_NAME,
  maxLength: clazz.PAYLOAD_LENGTH,
  minLength: clazz.FIELDS.filter((f) => !f.extension)
    .reduce((sum, f) => sum + f.size * Math.max(1, f.length), 0),
  crcExtra: clazz.MAGIC_NUMBER,
}))
console.log(toJson({ messages, magic: mappings.MSG_ID_MAGIC_NUMBER }))
