// Reads a recording made with `naoloop record --foxglove` as Foxglove would open it, with
// @mcap/core's indexed reader: every channel with its encodings and schema, the message count,
// and the first message of each decoded (JSON for the native channels, CDR through
// @foxglove/omgidl-serialization for the topics themselves).
//
//   node check_native_mcap.mjs FILE
//
// Prints one JSON document {ok, channels: {TOPIC: {message_encoding, schema_name, schema_encoding,
// count, first}}}; exit 0 if every message decoded, 1 otherwise, 2 on bad usage.
import { McapIndexedReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress as zstdDecompress } from "fzstd";
import { readFile } from "node:fs/promises";

const file = process.argv[2];
if (file === undefined) {
  process.stderr.write("usage: node check_native_mcap.mjs FILE\n");
  process.exit(2);
}

const bytes = await readFile(file);
const readable = {
  size: async () => BigInt(bytes.byteLength),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset) + Number(size)),
};
const decompressHandlers = { zstd: (buffer, size) => zstdDecompress(buffer, new Uint8Array(Number(size))) };
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });

const channels = {};
const decoders = new Map();
const errors = [];
for (const channel of reader.channelsById.values()) {
  const schema = reader.schemasById.get(channel.schemaId);
  channels[channel.topic] = { message_encoding: channel.messageEncoding, schema_name: schema?.name,
                              schema_encoding: schema?.encoding, count: 0 };
  if (schema?.encoding === "omgidl") {
    decoders.set(channel.id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
  } else if (schema?.encoding === "jsonschema") {
    JSON.parse(new TextDecoder().decode(schema.data));  // the schema itself must be JSON
  }
}

function summarise(message) {
  const out = {};
  for (const [key, value] of Object.entries(message)) {
    if (typeof value === "string" && value.length > 200) out[key] = { base64_bytes: Buffer.from(value, "base64").length };
    else if (ArrayBuffer.isView(value) && value.length > 32) out[key] = { length: value.length };
    else out[key] = value;
  }
  return out;
}

for await (const message of reader.readMessages()) {
  const channel = reader.channelsById.get(message.channelId);
  const entry = channels[channel.topic];
  entry.count += 1;
  try {
    const decoded = channel.messageEncoding === "json"
      ? JSON.parse(new TextDecoder().decode(message.data))
      : decoders.get(channel.id).readMessage(message.data);
    if (entry.first === undefined) entry.first = summarise(decoded);
  } catch (e) {
    errors.push(`${channel.topic}: ${e.message}`);
  }
}

process.stdout.write(JSON.stringify({ ok: errors.length === 0, errors, channels },
                                    (k, v) => (typeof v === "bigint" ? v.toString() : v)) + "\n");
process.exit(errors.length === 0 ? 0 : 1);
