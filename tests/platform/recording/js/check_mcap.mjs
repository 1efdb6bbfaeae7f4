// Independent check of an MCAP file with the reference TypeScript libraries:
//   node check_mcap.mjs FILE [--max-decoded N]
//
// - @mcap/core McapIndexedReader: footer, summary (its CRC), chunk indexes, messages read through
//   the indexes with chunk CRCs checked;
// - @mcap/core McapStreamReader: the whole file record by record with every CRC it knows checked;
// - the data section CRC, every Message Index entry, the Statistics record and the Summary Offset
//   records checked here against the records themselves;
// - every message decoded with @foxglove/omgidl-serialization from its channel's IDL schema.
//
// Prints one JSON document: {ok, errors, header, statistics, checks, topics: {TOPIC: {type, count,
// decoded: [...]}}}. 64-bit integers are printed as strings, long byte arrays as {length, crc32}.
// Exit code 0 if every check passed, 1 otherwise, 2 on bad usage.
import { crc32 } from "@foxglove/crc";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress as zstdDecompress } from "fzstd";
import { open, readFile } from "node:fs/promises";

const OP = { MESSAGE: 0x05, CHUNK: 0x06, MESSAGE_INDEX: 0x07, DATA_END: 0x0f };

function usage() {
  process.stderr.write("usage: node check_mcap.mjs FILE [--max-decoded N]\n");
  process.exit(2);
}

const args = process.argv.slice(2);
if (args.length < 1) usage();
const file = args[0];
let maxDecoded = 100000;
for (let i = 1; i < args.length; ++i) {
  if (args[i] === "--max-decoded" && i + 1 < args.length) maxDecoded = Number(args[++i]);
  else usage();
}

const errors = [];
const fail = (text) => errors.push(text);

// Every chunk is read three times (indexed reader, stream reader, index checks below); fzstd is
// plain JavaScript, so each chunk is decompressed once and handed out again, keyed by its
// compressed bytes (length and CRC). Both readers check the uncompressed CRC of what they get.
const decompressed = new Map();
let decompressedBytes = 0;
const kMaxCachedBytes = 2 ** 31;
const decompressStats = { decompressed: 0, reused: 0 };
const decompressHandlers = {
  zstd: (buffer, size) => {
    const key = `${buffer.byteLength}:${size}:${crc32(buffer)}`;
    const cached = decompressed.get(key);
    if (cached) {
      ++decompressStats.reused;
      return cached;
    }
    const out = zstdDecompress(buffer, new Uint8Array(Number(size)));
    if (out.byteLength !== Number(size)) throw new Error(`zstd: ${out.byteLength} bytes, expected ${size}`);
    ++decompressStats.decompressed;
    if (decompressedBytes + out.byteLength <= kMaxCachedBytes) {
      decompressed.set(key, out);
      decompressedBytes += out.byteLength;
    }
    return out;
  },
};

// JSON-friendly copy of a decoded value.
function plain(value) {
  if (typeof value === "bigint") return value.toString();
  if (value instanceof Uint8Array || value instanceof Int8Array) {
    if (value.length > 64) return { length: value.length, crc32: crc32(new Uint8Array(value.buffer, value.byteOffset, value.byteLength)) };
    return Array.from(value);
  }
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value !== null && typeof value === "object") {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = plain(v);
    return out;
  }
  return value;
}

const u64 = (view, at) => view.getBigUint64(at, true);

async function main() {
  const bytes = new Uint8Array(await readFile(file));
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const handle = await open(file, "r");
  const readable = {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, size) => {
      const buffer = new Uint8Array(Number(size));
      const { bytesRead } = await handle.read(buffer, 0, Number(size), Number(offset));
      if (bytesRead !== Number(size)) throw new Error(`short read at ${offset}`);
      return buffer;
    },
  };

  const checks = {};
  const topics = {};

  // --- the indexed reader: summary, chunk indexes, messages through the indexes ---
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  checks.summary_crc = reader.footer.summaryCrc !== 0 ? "checked" : "absent";
  if (reader.footer.summaryCrc === 0) fail("footer has no summary CRC");
  const decoders = new Map();
  const decoderFor = (channel) => {
    if (!decoders.has(channel.schemaId)) {
      const schema = reader.schemasById.get(channel.schemaId);
      if (!schema) throw new Error(`channel ${channel.topic} has no schema in the summary`);
      if (schema.encoding !== "omgidl") throw new Error(`schema ${schema.name} is ${schema.encoding}, not omgidl`);
      const definitions = parseIDL(new TextDecoder().decode(schema.data));
      decoders.set(channel.schemaId, new MessageReader(schema.name, definitions));
    }
    return decoders.get(channel.schemaId);
  };
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    topics[channel.topic] = {
      channel_id: channel.id,
      type: schema ? schema.name : null,
      schema_encoding: schema ? schema.encoding : null,
      message_encoding: channel.messageEncoding,
      metadata: Object.fromEntries(channel.metadata),
      count: 0,
      decode_errors: 0,
      decoded: [],
    };
    if (channel.messageEncoding !== "cdr") fail(`${channel.topic}: message encoding ${channel.messageEncoding}`);
  }
  const channelTopic = (id) => reader.channelsById.get(id).topic;
  let lastLogTime = -1n;
  let outOfOrder = 0;
  let minLog = null;
  let maxLog = null;
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(message.channelId);
    const entry = topics[channel.topic];
    ++entry.count;
    if (message.logTime < lastLogTime) ++outOfOrder;
    lastLogTime = message.logTime;
    if (minLog === null || message.logTime < minLog) minLog = message.logTime;
    if (maxLog === null || message.logTime > maxLog) maxLog = message.logTime;
    try {
      const decoded = decoderFor(channel).readMessage(message.data);
      if (entry.decoded.length < maxDecoded) {
        entry.decoded.push({
          log_time: message.logTime.toString(),
          publish_time: message.publishTime.toString(),
          sequence: message.sequence,
          message: plain(decoded),
        });
      }
    } catch (e) {
      if (entry.decode_errors++ === 0) fail(`${channel.topic}: decode failed: ${e.message}`);
    }
  }
  checks.indexed_out_of_order = outOfOrder;
  if (outOfOrder > 0) fail(`readMessages returned ${outOfOrder} messages out of log-time order`);

  // --- the stream reader: every record, every CRC it checks ---
  const stream = new McapStreamReader({ validateCrcs: true, includeChunks: true, decompressHandlers });
  stream.append(bytes);
  const streamCounts = new Map();
  const seenSchemas = new Set();
  const seenChannels = new Set();
  let dataEnd = null;
  let streamChunks = 0;
  let footer = null;
  for (let record; (record = stream.nextRecord()); ) {
    switch (record.type) {
      case "Schema":
        seenSchemas.add(record.id);
        break;
      case "Channel":
        if (record.schemaId !== 0 && !seenSchemas.has(record.schemaId)) fail(`channel ${record.id} before its schema`);
        seenChannels.add(record.id);
        break;
      case "Message":
        if (!seenChannels.has(record.channelId)) fail(`message on channel ${record.channelId} before the channel`);
        if (dataEnd === null) streamCounts.set(record.channelId, (streamCounts.get(record.channelId) ?? 0) + 1);
        break;
      case "Chunk":
        ++streamChunks;
        break;
      case "DataEnd":
        dataEnd = record;
        break;
      case "Footer":
        footer = record;
        break;
      default:
        break;
    }
  }
  if (!stream.done()) fail("stream reader did not reach the end of the file");
  if (footer === null) fail("stream reader found no footer");
  checks.stream_chunks = streamChunks;

  // --- data section CRC: every byte before the Data End record ---
  const dataEndOffset = Number(reader.footer.summaryStart) - 13;
  if (view.getUint8(dataEndOffset) !== OP.DATA_END) fail("no Data End record before the summary");
  if (!dataEnd || dataEnd.dataSectionCrc === 0) {
    fail("no data section CRC");
  } else {
    const crc = crc32(bytes.subarray(0, dataEndOffset));
    checks.data_section_crc = crc === dataEnd.dataSectionCrc ? "ok" : "mismatch";
    if (crc !== dataEnd.dataSectionCrc) fail(`data section CRC ${crc}, recorded ${dataEnd.dataSectionCrc}`);
  }

  // --- chunk and message indexes against the chunks ---
  let indexEntries = 0;
  for (const index of reader.chunkIndexes) {
    const at = Number(index.chunkStartOffset);
    if (view.getUint8(at) !== OP.CHUNK) {
      fail(`chunk index points to ${at}, not a chunk`);
      continue;
    }
    if (BigInt(9) + u64(view, at + 1) !== index.chunkLength) fail(`chunk at ${at}: length differs from its index`);
    let p = at + 9;
    const startTime = u64(view, p);
    const endTime = u64(view, p + 8);
    const uncompressedSize = u64(view, p + 16);
    p += 28;
    const compressionLength = view.getUint32(p, true);
    const compression = new TextDecoder().decode(bytes.subarray(p + 4, p + 4 + compressionLength));
    p += 4 + compressionLength;
    const recordsLength = Number(u64(view, p));
    p += 8;
    let records = bytes.subarray(p, p + recordsLength);
    if (compression !== "") records = decompressHandlers[compression](records, uncompressedSize);
    if (compression !== index.compression) fail(`chunk at ${at}: compression differs from its index`);
    if (startTime !== index.messageStartTime || endTime !== index.messageEndTime) fail(`chunk at ${at}: times differ from its index`);
    const rv = new DataView(records.buffer, records.byteOffset, records.byteLength);
    // The messages of the chunk, by offset.
    const messages = new Map();
    const perChannel = new Map();
    for (let q = 0; q < records.byteLength; ) {
      const opcode = rv.getUint8(q);
      const length = Number(u64(rv, q + 1));
      if (opcode === OP.MESSAGE) {
        const channelId = rv.getUint16(q + 9, true);
        const logTime = u64(rv, q + 15);
        messages.set(q, { channelId, logTime });
        perChannel.set(channelId, (perChannel.get(channelId) ?? 0) + 1);
        if (logTime < startTime || logTime > endTime) fail(`chunk at ${at}: message outside the chunk's time range`);
      }
      q += 9 + length;
    }
    const indexed = [...index.messageIndexOffsets.keys()].sort();
    const present = [...perChannel.keys()].sort();
    if (JSON.stringify(indexed) !== JSON.stringify(present)) fail(`chunk at ${at}: indexed channels ${indexed}, present ${present}`);
    for (const [channelId, offset] of index.messageIndexOffsets) {
      const o = Number(offset);
      if (view.getUint8(o) !== OP.MESSAGE_INDEX || view.getUint16(o + 9, true) !== channelId) {
        fail(`chunk at ${at}: index offset for channel ${channelId} is not its Message Index`);
        continue;
      }
      const entriesLength = view.getUint32(o + 11, true);
      const count = entriesLength / 16;
      if (count !== perChannel.get(channelId)) fail(`chunk at ${at}: channel ${channelId} indexes ${count} of ${perChannel.get(channelId)} messages`);
      for (let k = 0; k < count; ++k) {
        const time = u64(view, o + 15 + 16 * k);
        const messageOffset = Number(u64(view, o + 15 + 16 * k + 8));
        const m = messages.get(messageOffset);
        if (!m || m.channelId !== channelId || m.logTime !== time) fail(`chunk at ${at}: index entry ${k} of channel ${channelId} is wrong`);
        ++indexEntries;
      }
    }
  }
  checks.message_index_entries = indexEntries;
  checks.chunk_indexes = reader.chunkIndexes.length;

  // --- statistics against the messages ---
  const stats = reader.statistics;
  if (!stats) {
    fail("no Statistics record");
  } else {
    let total = 0;
    for (const entry of Object.values(topics)) {
      total += entry.count;
      const recorded = Number(stats.channelMessageCounts.get(entry.channel_id) ?? 0n);
      entry.statistics_count = recorded;
      entry.stream_count = streamCounts.get(entry.channel_id) ?? 0;
      if (recorded !== entry.count) fail(`statistics count ${recorded} for channel ${entry.channel_id}, read ${entry.count}`);
      if (entry.stream_count !== entry.count) fail(`stream reader counts ${entry.stream_count} for channel ${entry.channel_id}, indexed ${entry.count}`);
    }
    if (Number(stats.messageCount) !== total) fail(`statistics message count ${stats.messageCount}, read ${total}`);
    if (stats.chunkCount !== reader.chunkIndexes.length) fail(`statistics chunk count ${stats.chunkCount}, ${reader.chunkIndexes.length} chunk indexes`);
    if (stats.channelCount !== reader.channelsById.size) fail("statistics channel count is wrong");
    if (stats.schemaCount !== reader.schemasById.size) fail("statistics schema count is wrong");
    if (total > 0 && (stats.messageStartTime !== minLog || stats.messageEndTime !== maxLog)) fail("statistics times are wrong");
  }

  // --- summary offsets point at their groups ---
  for (const offset of reader.summaryOffsetsByOpcode.values()) {
    if (view.getUint8(Number(offset.groupStart)) !== offset.groupOpcode) fail(`summary offset of opcode ${offset.groupOpcode} is wrong`);
  }
  checks.summary_offsets = reader.summaryOffsetsByOpcode.size;
  checks.chunks_decompressed = decompressStats.decompressed;
  checks.chunks_reused = decompressStats.reused;
  await handle.close();

  return {
    header: { profile: reader.header.profile, library: reader.header.library },
    statistics: stats
      ? {
          message_count: stats.messageCount.toString(),
          chunk_count: stats.chunkCount,
          channel_count: stats.channelCount,
          schema_count: stats.schemaCount,
          message_start_time: stats.messageStartTime.toString(),
          message_end_time: stats.messageEndTime.toString(),
        }
      : null,
    checks,
    topics,
  };
}

let result;
try {
  result = await main();
} catch (e) {
  fail(`${e.message}`);
  result = {};
}
// Let the event loop end by itself: process.exit() could cut a long report short on a pipe.
process.stdout.write(JSON.stringify({ ok: errors.length === 0, errors, node: process.version, ...result }) + "\n");
process.exitCode = errors.length === 0 ? 0 : 1;
