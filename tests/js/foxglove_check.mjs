// Reads a recording the way Foxglove does: every message of an `omgidl`
// channel decoded with Foxglove's own OMG IDL parser and CDR deserializer
// (@foxglove/omgidl-parser, @foxglove/omgidl-serialization) from the schema
// text in the file, and every /scene message validated (ajv) against
// Foxglove's published foxglove.SceneUpdate JSON Schema (@foxglove/schemas).
// Prints one JSON line: messages decoded per topic, scene updates valid of
// all, the last world sample's step and robot count, the first errors.
import { McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import { readFileSync } from "node:fs";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import jsonschemas from "@foxglove/schemas/jsonschema.js";
import Ajv from "ajv";

const path = process.argv[2];
const stream = new McapStreamReader({
  decompressHandlers: { zstd: (d, size) => decompress(d, new Uint8Array(Number(size))) },
  validateCrcs: true,
});
stream.append(readFileSync(path));
const ajv = new Ajv({ strict: false });
const validScene = ajv.compile(jsonschemas.SceneUpdate);
const schemas = new Map(), channels = new Map(), readers = new Map();
const decoded = {}, errors = [];
let scenes = 0, scenesValid = 0, lastWorld = null;
const text = new TextDecoder();
for (let rec; (rec = stream.nextRecord()); ) {
  if (rec.type === "Schema") schemas.set(rec.id, rec);
  if (rec.type === "Channel") channels.set(rec.id, rec);
  if (rec.type !== "Message") continue;
  const channel = channels.get(rec.channelId), schema = schemas.get(channel.schemaId);
  try {
    if (schema.encoding === "omgidl") {
      let reader = readers.get(schema.id);
      if (!reader) readers.set(schema.id, (reader = new MessageReader(schema.name, parseIDL(text.decode(schema.data)))));
      const m = reader.readMessage(rec.data);
      decoded[channel.topic] = (decoded[channel.topic] ?? 0) + 1;
      if (channel.topic === "rp/world") lastWorld = m;
    } else if (schema.name === "foxglove.SceneUpdate") {
      scenes++;
      if (validScene(JSON.parse(text.decode(rec.data)))) scenesValid++;
      else if (errors.length < 5) errors.push(`/scene: ${ajv.errorsText(validScene.errors)}`);
    }
  } catch (e) {
    if (errors.length < 5) errors.push(`${channel.topic}: ${e.message}`);
  }
}
console.log(JSON.stringify({ decoded, scenes, scenesValid, worldStep: lastWorld?.step, worldRobots: lastWorld?.robots?.length, errors }));
