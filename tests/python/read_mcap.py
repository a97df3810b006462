"""Read a pathmodes MCAP file with the independent `mcap` package and print a JSON summary.

Usage: python read_mcap.py FILE.mcap

Decodes every message of every channel as JSON, validates it against its channel's JSON
schema (the `jsonschema` package), and prints: the header's profile and
library, the schemas (name, encoding, whether the schema data is a JSON object with a
title), per topic the message count, schema name and message encoding, the metadata
records, the mode messages (id, cost, states) and the scene's entity ids.
"""

import json
import sys

import jsonschema
from mcap.reader import make_reader


def main(path):
    with open(path, "rb") as f:
        reader = make_reader(f)
        header = reader.get_header()
        summary = reader.get_summary()
        schemas = {}
        validators = {}
        for schema in summary.schemas.values():
            parsed = json.loads(schema.data)
            jsonschema.Draft202012Validator.check_schema(parsed)
            validators[schema.id] = jsonschema.Draft202012Validator(parsed)
            schemas[schema.name] = {
                "encoding": schema.encoding,
                "title": parsed.get("title"),
                "required": parsed.get("required", []),
            }
        topics = {}
        modes = []
        problem = None
        scene_entities = []
        joint_states = {}
        for schema, channel, message in reader.iter_messages():
            decoded = json.loads(message.data)
            # Raises (and so fails the calling test) on a message its schema rejects.
            validators[schema.id].validate(decoded)
            entry = topics.setdefault(
                channel.topic,
                {
                    "count": 0,
                    "schema": schema.name if schema else None,
                    "encoding": channel.message_encoding,
                },
            )
            entry["count"] += 1
            if channel.topic == "/pathmodes/modes":
                modes.append(
                    {"id": decoded["id"], "cost": decoded["cost"], "states": decoded["states"]}
                )
            elif channel.topic == "/pathmodes/problem":
                problem = decoded
            elif channel.topic == "/pathmodes/scene":
                scene_entities.extend(e["id"] for e in decoded["entities"])
            elif channel.topic.endswith("/joint_states"):
                j = joint_states.setdefault(channel.topic, {"times": [], "positions": []})
                j["times"].append(message.log_time)
                j["positions"].append(decoded["position"])
                j["name"] = decoded["name"]
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        statistics = summary.statistics
        print(
            json.dumps(
                {
                    "profile": header.profile,
                    "library": header.library,
                    "chunk_compression": sorted(
                        {c.compression for c in summary.chunk_indexes}
                    ),
                    "chunk_indexes": len(summary.chunk_indexes),
                    "message_count": statistics.message_count if statistics else None,
                    "schemas": schemas,
                    "topics": topics,
                    "metadata": metadata,
                    "problem": problem,
                    "modes": modes,
                    "scene_entities": scene_entities,
                    "joint_states": joint_states,
                }
            )
        )


if __name__ == "__main__":
    main(sys.argv[1])
