// An independent reading of an MCAP file by @mcap/core (the reference
// TypeScript implementation): the file is read twice, by the indexed reader
// (footer, summary, chunk and message indexes, CRCs validated) and by the
// stream reader (every record in order, CRCs validated), and what both
// found is printed as one JSON object: messages per topic, schemas,
// channels, statistics, attachments, metadata, and per topic a SHA-256 of
// its messages' bytes in order. Exits 1 if the two readings
// disagree or either throws.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import { createHash } from "node:crypto";
import { open, readFile } from "node:fs/promises";

const path = process.argv[2];
const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };

async function indexed() {
  const fh = await open(path, "r");
  const readable = {
    size: async () => BigInt((await fh.stat()).size),
    read: async (offset, size) => {
      const buf = new Uint8Array(Number(size));
      await fh.read(buf, 0, Number(size), Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const perTopic = {};
  const firstBytes = {};
  const hashes = {};
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const topic = reader.channelsById.get(m.channelId).topic;
    perTopic[topic] = (perTopic[topic] ?? 0) + 1;
    // The messages' bytes in log-time order, each after its length.
    const h = (hashes[topic] ??= createHash("sha256"));
    const len = Buffer.alloc(4);
    len.writeUInt32LE(m.data.length);
    h.update(len).update(m.data);
    if (!(topic in firstBytes)) firstBytes[topic] = Buffer.from(m.data).subarray(0, 4).toString("hex");
  }
  const attachments = [];
  for await (const a of reader.readAttachments({ validateCrcs: true })) attachments.push({ name: a.name, mediaType: a.mediaType, bytes: a.data.length });
  const metadata = [];
  for await (const md of reader.readMetadata()) metadata.push({ name: md.name, keys: [...md.metadata.keys()] });
  const st = reader.statistics;
  await fh.close();
  const digests = Object.fromEntries(Object.entries(hashes).map(([t, h]) => [t, h.digest("hex")]));
  return {
    perTopic,
    digests,
    firstBytes,
    schemas: [...reader.schemasById.values()].map((s) => ({ name: s.name, encoding: s.encoding })),
    channels: [...reader.channelsById.values()].map((c) => ({ topic: c.topic, messageEncoding: c.messageEncoding, schemaId: c.schemaId })),
    statistics: st && { messageCount: Number(st.messageCount), chunkCount: st.chunkCount, channelCount: st.channelCount },
    chunks: reader.chunkIndexes.map((c) => c.compression),
    attachments,
    metadata,
  };
}

async function streamed() {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(await readFile(path));
  const channels = new Map();
  const perTopic = {};
  let rec;
  while ((rec = reader.nextRecord())) {
    if (rec.type === "Channel") channels.set(rec.id, rec.topic);
    if (rec.type === "Message") {
      const topic = channels.get(rec.channelId);
      perTopic[topic] = (perTopic[topic] ?? 0) + 1;
    }
  }
  if (!reader.done()) throw new Error("stream reader: file did not end with the footer and magic");
  return perTopic;
}

try {
  const a = await indexed();
  const b = await streamed();
  const same = JSON.stringify(Object.entries(a.perTopic).sort()) === JSON.stringify(Object.entries(b).sort());
  console.log(JSON.stringify({ ...a, streamAgrees: same }));
  process.exit(same ? 0 : 1);
} catch (e) {
  console.error(`mcap_check: ${path}: ${e.message}`);
  process.exit(1);
}
