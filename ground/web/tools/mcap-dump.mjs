// Reads an MCAP file with the reference reader (@mcap/core) twice and prints
// what it found as JSON on stdout, for the export test of mvip-archive:
//  - indexed: footer, summary, chunk and message indexes (what Foxglove uses
//    to seek), every message with its channel, sequence, times and bytes;
//  - decoded: every message's bytes decoded with its channel's omgidl schema
//    by Foxglove's own deserializer (@foxglove/omgidl-serialization);
//  - streamed: every record front to back with CRC validation.
// Exit 1 with the reader's message when either read fails.
import { readFile } from "node:fs/promises";
import omgidlParser from "@foxglove/omgidl-parser";  // CommonJS: no named exports
import omgidlSerialization from "@foxglove/omgidl-serialization";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";

const { parseIDL } = omgidlParser;
const { MessageReader } = omgidlSerialization;
const path = process.argv[2];
if (!path) {
  console.error("usage: mcap-dump.mjs FILE.mcap");
  process.exit(2);
}

const bytes = new Uint8Array(await readFile(path));
const readable = {
  size: async () => BigInt(bytes.byteLength),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};

try {
  const reader = await McapIndexedReader.Initialize({ readable });
  const channels = [...reader.channelsById.values()].map((c) => {
    const schema = reader.schemasById.get(c.schemaId);
    return {
      id: c.id, topic: c.topic, messageEncoding: c.messageEncoding, metadata: Object.fromEntries(c.metadata),
      schemaName: schema?.name, schemaEncoding: schema?.encoding, schemaText: new TextDecoder().decode(schema?.data),
    };
  });
  const decoders = new Map();
  for (const c of channels) decoders.set(c.id, new MessageReader(c.schemaName, parseIDL(c.schemaText)));
  const messages = [];
  for await (const m of reader.readMessages()) {
    messages.push({
      topic: reader.channelsById.get(m.channelId).topic, sequence: m.sequence,
      logTime: m.logTime.toString(), publishTime: m.publishTime.toString(), data: Buffer.from(m.data).toString("hex"),
      decoded: decoders.get(m.channelId).readMessage(m.data),
    });
  }
  const stats = reader.statistics;
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(bytes);
  const streamed = {};
  for (let r; (r = stream.nextRecord()); ) streamed[r.type] = (streamed[r.type] ?? 0) + 1;
  if (!stream.done()) throw new Error("the stream reader did not reach the end magic");
  // JSON has no 64-bit integers and no NaN or infinities: decimal strings and
  // "nan", "inf", "-inf", as mvip-archive's own JSON export writes them.
  const nonFinite = (v) => (Number.isNaN(v) ? "nan" : v > 0 ? "inf" : "-inf");
  const text = (k, v) =>
    typeof v === "bigint" ? v.toString()
    : typeof v === "number" && !Number.isFinite(v) ? nonFinite(v)
    : ArrayBuffer.isView(v) ? Array.from(v, (x) => (typeof x === "number" && !Number.isFinite(x) ? nonFinite(x) : x))
    : v;
  console.log(JSON.stringify({
    channels, messages, chunkIndexes: reader.chunkIndexes.length, streamed,
    statistics: stats && { messageCount: stats.messageCount.toString(), chunkCount: stats.chunkCount },
  }, text));
} catch (e) {
  console.error(`${path}: ${e.message}`);
  process.exit(1);
}
