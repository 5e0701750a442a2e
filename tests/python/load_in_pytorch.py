#!/usr/bin/python3
"""Loads a guidescout Q-network into PyTorch, as the README tells users to, and
checks its Q-values against the ones guidescout computed.

usage: load_in_pytorch.py MODEL.safetensors CASES.json
CASES.json: {"hidden": [128, 128], "cases": [{"obs": [...], "q": [...]}, ...]}
"""
import json
import struct
import sys

import numpy as np
import torch


def load_safetensors(path):
    """The safetensors format by hand: 8-byte header length, JSON header, data."""
    with open(path, "rb") as f:
        n = struct.unpack("<Q", f.read(8))[0]
        header = json.loads(f.read(n))
        data = f.read()
    tensors = {}
    for name, info in header.items():
        if name == "__metadata__":
            continue
        # The README promises float32 tensors; a file of another dtype must fail here, not be misread.
        if info["dtype"] != "F32":
            sys.exit(f"{path}: tensor {name} is {info['dtype']}, expected F32")
        begin, end = info["data_offsets"]
        array = np.frombuffer(data[begin:end], dtype="<f4").reshape(info["shape"])
        tensors[name] = torch.from_numpy(array.copy())
    return tensors


def main():
    model_path, cases_path = sys.argv[1], sys.argv[2]
    with open(cases_path) as f:
        cases = json.load(f)
    state = load_safetensors(model_path)
    widths = [state["0.weight"].shape[1]] + cases["hidden"] + [5]
    layers = []
    for i in range(len(widths) - 1):
        layers.append(torch.nn.Linear(widths[i], widths[i + 1]))
        if i + 2 < len(widths):
            layers.append(torch.nn.ReLU())
    net = torch.nn.Sequential(*layers)
    net.load_state_dict(state)  # strict: every name and shape must match
    worst = 0.0
    with torch.no_grad():
        for case in cases["cases"]:
            q = net(torch.tensor(case["obs"], dtype=torch.float32))
            worst = max(worst, float((q - torch.tensor(case["q"])).abs().max()))
            if int(q.argmax()) != int(np.argmax(case["q"])):
                print("argmax differs for", case["obs"])
                return 1
    print("max |q_torch - q_guidescout| =", worst)
    return 0 if worst < 1e-4 else 1


if __name__ == "__main__":
    sys.exit(main())
