"""A model folder as gs-eval, the scouts and load_policy read it: scout1.safetensors,
scout2.safetensors, ... (an MLP each, PyTorch's nn.Sequential names "0.weight",
"0.bias", "2.weight", ...) beside the config.yaml that trained it."""
import json
import os
import struct

import numpy as np


def write_safetensors(path, tensors, metadata=None):
    """Named float32 arrays as a safetensors file, written atomically."""
    header, blobs, offset = {}, [], 0
    if metadata:
        header["__metadata__"] = {str(k): str(v) for k, v in metadata.items()}
    for name, array in tensors.items():
        data = np.ascontiguousarray(array, dtype="<f4").tobytes()
        header[name] = {"dtype": "F32", "shape": list(np.shape(array)), "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    text = json.dumps(header).encode()
    text += b" " * (-len(text) % 8)
    with open(path + ".tmp", "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + b"".join(blobs))
    os.replace(path + ".tmp", path)


def read_safetensors(path):
    """{name: float32 array} of a safetensors file (the format's three parts: an 8-byte
    little-endian header length, a JSON header, the data)."""
    with open(path, "rb") as f:
        size = struct.unpack("<Q", f.read(8))[0]
        header = json.loads(f.read(size))
        data = f.read()
    header.pop("__metadata__", None)
    out = {}
    for name, entry in header.items():
        if entry["dtype"] != "F32":
            raise ValueError(f"{path}: tensor {name} is {entry['dtype']}, not F32")
        begin, end = entry["data_offsets"]
        out[name] = np.frombuffer(data[begin:end], dtype="<f4").reshape(entry["shape"]).copy()
    return out


def save_model(folder, scouts_layers, config, input_scale=1.0):
    """scouts_layers: per scout, its Linear layers as (weight [out, in], bias [out])
    pairs, ReLU between them, acting on coordinates times input_scale (folded into
    the first layer, as gs-train does, so the files act on raw coordinates)."""
    os.makedirs(folder, exist_ok=True)
    for i, layers in enumerate(scouts_layers):
        tensors = {}
        for k, (weight, bias) in enumerate(layers):
            weight = np.asarray(weight, dtype=np.float32) * (input_scale if k == 0 else 1.0)
            tensors[f"{2 * k}.weight"], tensors[f"{2 * k}.bias"] = weight, np.asarray(bias, dtype=np.float32)
        write_safetensors(os.path.join(folder, f"scout{i + 1}.safetensors"), tensors)
    path = os.path.join(folder, "config.yaml")
    with open(path + ".tmp", "w") as f:
        f.write(config.to_yaml())
    os.replace(path + ".tmp", path)
