// usage: node foxglove_view_client.mjs URL SCOUTS ITEMS [--stay]
// The npm package @foxglove/ws-protocol's client against gs-view: it must say
// serverInfo, advertise each channel with its JSON Schema, and send the state and link
// channels' messages, which decode as the wire types they name. Prints what it got;
// exit 0, 1 on a failure or a timeout, 77 (skip) when the npm packages are missing.
// --stay: stay subscribed, checking every message, until killed (bench/record_bench.py).
let wsp, WebSocket;
try {
  wsp = (await import('@foxglove/ws-protocol')).default;
  ({ WebSocket } = await import('ws'));
} catch (e) {
  if (e.code === 'ERR_MODULE_NOT_FOUND') { console.log('SKIP: npm packages missing: run npm ci in tests/web'); process.exit(77); }
  throw e;
}
const { FoxgloveClient } = wsp;
const [url, scouts, items] = [process.argv[2], Number(process.argv[3]), Number(process.argv[4])];
const stay = process.argv[5] === '--stay';
const fields = 2 * (1 + scouts + items);
const want = { 'gs/view/world': 5, 'gs/view/scout': 5, 'gs/channel/stats': 2 };
const got = {}, seen = {}, topics = new Map();
const fail = (why) => { console.log(`FAIL: ${why}`); process.exit(1); };
if (!stay) setTimeout(() => fail(`timeout; got ${JSON.stringify(got)}`), 20000).unref();

const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
client.on('serverInfo', (info) => {
  if (info.metadata?.scouts !== String(scouts)) fail(`serverInfo metadata ${JSON.stringify(info.metadata)}`);
  console.log('serverInfo', info.name, JSON.stringify(info.capabilities));
});
client.on('advertise', (channels) => {
  for (const c of channels) {
    if (c.encoding !== 'json' || c.schemaEncoding !== 'jsonschema') fail(`channel ${c.topic}: ${c.encoding}/${c.schemaEncoding}`);
    if (JSON.parse(c.schema).title !== c.schemaName) fail(`channel ${c.topic}: schema titled ${JSON.parse(c.schema).title}`);
    if (c.topic in want) topics.set(client.subscribe(c.id), c.topic);
  }
  if (topics.size !== Object.keys(want).length) fail(`advertised ${channels.map((c) => c.topic)}`);
});
const checks = {
  'gs/view/world': (m) => m.fields.length === fields && Number.isInteger(m.episode) && Number.isInteger(m.step),
  'gs/view/scout': (m) => m.scout >= 1 && m.scout <= scouts && (m.fields.length === fields || m.fields.length === 0),
  'gs/channel/stats': (m) => m.scout >= 1 && m.scout <= scouts && m.flipped <= m.bits,
};
client.on('message', ({ subscriptionId, data }) => {
  const topic = topics.get(subscriptionId);
  const m = JSON.parse(new TextDecoder().decode(data));
  if (!checks[topic](m)) fail(`${topic}: ${JSON.stringify(m)}`);
  got[topic] = (got[topic] ?? 0) + 1;
  seen[topic] = m;
  if (!stay && Object.entries(want).every(([t, n]) => (got[t] ?? 0) >= n)) {
    console.log(JSON.stringify({ got, last: seen }));
    client.close();
    process.exit(0);
  }
});
client.on('error', (e) => fail(String(e)));
