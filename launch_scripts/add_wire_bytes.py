#!/usr/bin/env python3
"""Adds the bytes a run put on the wire (from its tshark capture) to its
summary.json as traffic.rtps_bytes, grouped like the payload counts."""
import json
import os
import re
import sys

summary_path, data_path, all_path = sys.argv[1:4]
per_topic = {}
for line in open(data_path):
    parts = line.rstrip("\n").split("\t")
    if len(parts) < 2 or not parts[1]:
        continue
    topic = re.sub(r"^rp/robot_\d+/", "rp/robot_*/", parts[0] or "(unknown)")
    entry = per_topic.setdefault(topic, {"frames": 0, "bytes": 0})
    entry["frames"] += 1
    entry["bytes"] += int(parts[1])
all_bytes = sum(int(l) for l in open(all_path) if l.strip())


def topic_bytes(name):
    return per_topic.get(name, {}).get("bytes", 0)


summary = json.load(open(summary_path))
summary["traffic"]["rtps_bytes"] = {
    "note": "frames carrying user DATA submessages, whole frame length; all_frames adds discovery, heartbeats, acknacks",
    "robot_controller": topic_bytes("rp/gc_request") + topic_bytes("rp/robot_*/gc_reply"),
    "robot_physics": topic_bytes("rp/robot_command") + topic_bytes("rp/robot_*/state"),
    "user_data_frames": sum(e["bytes"] for e in per_topic.values()),
    "all_frames": all_bytes,
    "per_topic": per_topic,
}
with open(summary_path, "w") as f:
    json.dump(summary, f, indent=2)
    f.write("\n")
report = os.path.join(os.path.dirname(summary_path), "report.md")
if os.path.exists(report):
    w = summary["traffic"]["rtps_bytes"]
    with open(report, "a") as f:
        f.write(f"On the wire (UDP capture): robot–controller {w['robot_controller']}, "
                f"robot–physics {w['robot_physics']}, all frames {w['all_frames']}.\n")
