#!/usr/bin/env python3
"""Writes the small glTF files the scene tests read. The values are chosen by
hand (see the comments and the expectations in gltf_import_test.cpp); this
script only does the byte packing and base64 that nobody should do by hand.
Run it from this folder; the files are committed, so it is only needed when
a file is changed."""
import base64, json, struct, zlib


def uri(data, mime="application/octet-stream"):
    return f"data:{mime};base64," + base64.b64encode(data).decode()


def pad4(data):
    return data + b"\0" * (-len(data) % 4)


def write_json(name, doc):
    with open(name, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def png_rgba(width, height, pixels):
    rows = b"".join(b"\0" + bytes(pixels[y * width * 4:(y + 1) * width * 4]) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


ASSET = {"version": "2.0", "generator": "fovea tests/unit/scene/data/make_data.py"}
TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def triangle_doc(buffer_uri, buffer_len, index_type=5121, index_bytes=b"\0\1\2"):
    return {
        "asset": ASSET,
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "triangle", "mesh": 0, "translation": [0, 0, -2]}],
        "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"uri": buffer_uri, "byteLength": buffer_len}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": len(index_bytes)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": index_type, "count": 3, "type": "SCALAR"}],
    }


# 1. Embedded buffer, no normals (computed: +Z), unsigned byte indices.
data = TRIANGLE + b"\0\1\2"
write_json("triangle_embedded.gltf", triangle_doc(uri(data), len(data)))

# 2. Hierarchy with an external .bin, unsigned short indices, two lights, a camera.
data = TRIANGLE + struct.pack("<3H", 0, 1, 2)
with open("hierarchy.bin", "wb") as f:
    f.write(data)
s45 = 0.7071067811865476
doc = triangle_doc("hierarchy.bin", len(data), 5123, struct.pack("<3H", 0, 1, 2))
doc["scenes"] = [{"nodes": [0, 3, 4]}]
doc["nodes"] = [
    {"name": "root", "translation": [1, 0, 0], "rotation": [0, 0, s45, s45], "children": [1]},
    {"name": "child", "translation": [1, 0, 0], "scale": [2, 2, 2], "mesh": 0, "children": [2]},
    {"name": "lamp", "translation": [0, 0, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    # Rotated -90 degrees about X, so its -Z (the light direction) points down.
    {"name": "sun", "matrix": [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 10, 0, 1],
     "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"name": "eye", "camera": 0, "translation": [0, 1.7, 5]},
]
doc["extensionsUsed"] = ["KHR_lights_punctual"]
doc["extensions"] = {"KHR_lights_punctual": {"lights": [
    {"name": "candle", "type": "point", "color": [1, 0.8, 0.5], "intensity": 20, "range": 5},
    {"name": "daylight", "type": "directional", "intensity": 3}]}}
doc["cameras"] = [{"name": "eye", "type": "perspective",
                   "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}]
write_json("hierarchy.gltf", doc)

# 3. Interleaved position/normal/uv (stride 32), uint32 indices, two primitives
#    (the second is POINTS and must be skipped), a textured material.
verts = [((0, 0, 0), (0, 0, 1), (0, 0)), ((2, 0, 0), (0, 0, 1), (1, 0)),
         ((2, 3, 0), (0, 1, 0), (1, 1)), ((0, 3, 0), (0, 0, 1), (0, 1))]
data = b"".join(struct.pack("<8f", *p, *n, *t) for p, n, t in verts) + struct.pack("<6I", 0, 1, 2, 0, 2, 3)
png = png_rgba(2, 1, [255, 0, 0, 255, 0, 255, 0, 128])
write_json("interleaved.gltf", {
    "asset": ASSET,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "quad", "mesh": 0}],
    "meshes": [{"name": "quad", "primitives": [
        {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0},
        {"attributes": {"POSITION": 0}, "mode": 0}]}],
    "materials": [{"name": "tiles", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0, "roughnessFactor": 0.5,
        "baseColorTexture": {"index": 0}}}],
    "textures": [{"source": 0}],
    "images": [{"name": "red-green", "uri": uri(png, "image/png")}],
    "buffers": [{"uri": uri(data), "byteLength": len(data)}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 128, "byteStride": 32},
                    {"buffer": 0, "byteOffset": 128, "byteLength": 24}],
    "accessors": [
        {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [0, 0, 0], "max": [2, 3, 0]},
        {"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 0, "byteOffset": 24, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 1, "componentType": 5125, "count": 6, "type": "SCALAR"}],
})

# 4. Sparse: POSITION replaces vertex 1 by (4,0,0); TEXCOORD_0 has no
#    bufferView (zeros) and sets vertex 2 to (0.5, 0.25). No indices.
data = TRIANGLE + pad4(b"\1") + struct.pack("<3f", 4, 0, 0) + pad4(b"\2") + struct.pack("<2f", 0.5, 0.25)
write_json("sparse.gltf", {
    "asset": ASSET,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "sparse", "mesh": 0}],
    "meshes": [{"name": "sparse", "primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}],
    "buffers": [{"uri": uri(data), "byteLength": len(data)}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 1},
                    {"buffer": 0, "byteOffset": 40, "byteLength": 12},
                    {"buffer": 0, "byteOffset": 52, "byteLength": 1},
                    {"buffer": 0, "byteOffset": 56, "byteLength": 8}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
         "min": [0, 0, 0], "max": [4, 1, 0],
         "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5121},
                    "values": {"bufferView": 2}}},
        {"componentType": 5126, "count": 3, "type": "VEC2",
         "sparse": {"count": 1, "indices": {"bufferView": 3, "componentType": 5121},
                    "values": {"bufferView": 4}}}],
})

# Broken files: each has one defect, named in the file name.
def broken(name, doc):
    write_json("broken/" + name, doc)

good = TRIANGLE + b"\0\1\2"

doc = triangle_doc(uri(good), len(good))
doc["accessors"][0]["count"] = 4  # 48 bytes wanted from a 36-byte view
broken("accessor_past_buffer_view.gltf", doc)

doc = triangle_doc(uri(good), len(good))
doc["bufferViews"][0]["byteLength"] = 400  # view longer than its 39-byte buffer
broken("buffer_view_past_buffer.gltf", doc)

bad_index = TRIANGLE + b"\0\1\7"
broken("index_past_vertex_count.gltf", triangle_doc(uri(bad_index), len(bad_index)))

nan = struct.pack("<9f", 0, 0, 0, 1, float("nan"), 0, 0, 1, 0) + b"\0\1\2"
broken("nan_position.gltf", triangle_doc(uri(nan), len(nan)))
inf = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, float("inf"), 0) + b"\0\1\2"
broken("infinite_position.gltf", triangle_doc(uri(inf), len(inf)))

doc = triangle_doc(uri(good), len(good), 5126)  # float indices
broken("float_indices.gltf", doc)

doc = triangle_doc(uri(good), len(good))
doc["bufferViews"][0]["byteStride"] = 8  # smaller than a VEC3 of floats
broken("stride_too_small.gltf", doc)

sparse_bad = TRIANGLE + b"\0\1\2" + b"\x09" + struct.pack("<3f", 1, 1, 1)  # sparse index 9 of 3
doc = triangle_doc(uri(sparse_bad), len(sparse_bad))
doc["bufferViews"] += [{"buffer": 0, "byteOffset": 39, "byteLength": 1},
                       {"buffer": 0, "byteOffset": 40, "byteLength": 12}]
doc["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 2, "componentType": 5121},
                                 "values": {"bufferView": 3}}
broken("sparse_index_past_count.gltf", doc)

doc = triangle_doc(uri(good), len(good))
doc["nodes"] = [{"name": "a", "children": [1]}, {"name": "b", "children": [0], "mesh": 0}]
broken("node_cycle.gltf", doc)

doc = triangle_doc(uri(good), len(good))
doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
doc["meshes"][0]["primitives"][0]["material"] = 0
doc["textures"] = [{"source": 0}]
doc["images"] = [{"name": "garbage", "uri": uri(b"this is not a png", "image/png")}]
broken("image_does_not_decode.gltf", doc)

doc = triangle_doc("missing.bin", 39)
broken("missing_buffer_file.gltf", doc)

text = json.dumps(triangle_doc(uri(good), len(good)), indent=1)
with open("broken/truncated.gltf", "w") as f:
    f.write(text[: len(text) // 2])


def glb(doc, binary):
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    binary = pad4(binary)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


doc = triangle_doc(None, len(good))
del doc["buffers"][0]["uri"]
whole = glb(doc, good)
with open("triangle.glb", "wb") as f:
    f.write(whole)
with open("broken/wrong_length.glb", "wb") as f:
    f.write(whole[:8] + struct.pack("<I", len(whole) + 100) + whole[12:])
with open("broken/truncated.glb", "wb") as f:
    f.write(whole[:-10])
