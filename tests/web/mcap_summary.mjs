// node mcap_summary.mjs FILE.mcap: reads a recording with @mcap/core, both ways (the
// indexed reader: footer, summary, chunk indexes; the stream reader: every record
// in order), and prints one JSON line: per topic its schema, encodings, message
// count (both readers' and the summary's), whether log times increase, and the
// decoded messages of the topics named by --dump TOPIC,... . Exit 77 without the
// package (ctest: skipped), 1 when the two readers disagree.
import { open, readFile } from 'node:fs/promises';

let core;
try {
  core = await import('@mcap/core');
} catch (e) {
  if (e.code === 'ERR_MODULE_NOT_FOUND') {
    console.log('SKIP: @mcap/core is not installed: run "npm ci" in tests/web');
    process.exit(77);
  }
  throw e;
}
const { McapIndexedReader, McapStreamReader } = core;
const [file, flag, list] = process.argv.slice(2);
const dump = new Set(flag === '--dump' ? list.split(',') : []);
const text = new TextDecoder();

const fh = await open(file, 'r');
const readable = {
  size: async () => BigInt((await fh.stat()).size),
  read: async (off, len) => {
    const b = new Uint8Array(Number(len));
    await fh.read(b, 0, b.length, Number(off));
    return b;
  },
};
const indexed = await McapIndexedReader.Initialize({ readable });
const topics = {};
for (const [id, ch] of indexed.channelsById) {
  const schema = indexed.schemasById.get(ch.schemaId);
  topics[ch.topic] = {
    id, schema: schema?.name, schemaEncoding: schema?.encoding, messageEncoding: ch.messageEncoding,
    summaryCount: Number(indexed.statistics?.channelMessageCounts.get(id) ?? -1n),
    count: 0, streamCount: 0, increasing: true, messages: [],
  };
}
const byId = new Map(Object.values(topics).map((t) => [t.id, t]));
const last = new Map();
for await (const m of indexed.readMessages()) {
  const t = byId.get(m.channelId);
  t.count++;
  if (last.has(m.channelId) && m.logTime < last.get(m.channelId)) t.increasing = false;
  last.set(m.channelId, m.logTime);
  if (dump.has(indexed.channelsById.get(m.channelId).topic)) t.messages.push(JSON.parse(text.decode(m.data)));
}
await fh.close();

const stream = new McapStreamReader();
stream.append(await readFile(file));
for (let rec; (rec = stream.nextRecord()); ) if (rec.type === 'Message') byId.get(rec.channelId).streamCount++;
const agree = stream.done() && Object.values(topics).every((t) => t.count === t.streamCount && t.count === t.summaryCount);
for (const t of Object.values(topics)) if (!dump.has(Object.keys(topics).find((k) => topics[k] === t))) delete t.messages;
console.log(JSON.stringify({ topics, agree }));
process.exitCode = agree ? 0 : 1;  // not process.exit: it would cut a piped stdout short
