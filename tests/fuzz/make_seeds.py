#!/usr/bin/env python3
"""Writes the hand-made seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/.
The files are committed; rerun this only to change them (python3, standard library only).
Larger real inputs come from ../shared/assets at run time (tests/fuzz/run.sh), never copied."""
import base64, json, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# ---- glTF: one triangle; buffers as data URI, as the harness's b.bin, and as a GLB chunk
POS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
IDX = struct.pack("<4H", 0, 1, 2, 0)
BIN = POS + IDX


def gltf(uri=None, extra=None):
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
         "buffers": [{"byteLength": len(BIN)}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                         {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 0]},
                       {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]}
    if uri:
        g["buffers"][0]["uri"] = uri
    if extra:
        extra(g)
    return g


def glb(g):
    text = json.dumps(g, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    b = BIN + b"\0" * (-len(BIN) % 4)
    total = 12 + 8 + len(text) + 8 + len(b)
    return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(b), 0x004E4942) + b)


datauri = "data:application/octet-stream;base64," + base64.b64encode(BIN).decode()
put("gltf", "triangle_datauri.gltf", json.dumps(gltf(datauri)))
put("gltf", "triangle_external.gltf", json.dumps(gltf("b.bin")))
put("gltf", "triangle.glb", glb(gltf()))


def rich(g):
    g["nodes"] = [{"children": [1, 2], "scale": [-1, 1, 1]},
                  {"mesh": 0, "translation": [0, 0, -2], "rotation": [0, 0.7071, 0, 0.7071]},
                  {"camera": 0, "extensions": {"KHR_lights_punctual": {"light": 0}},
                   "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1]}]
    g["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}]
    g["extensionsUsed"] = ["KHR_lights_punctual"]
    g["extensionsRequired"] = ["KHR_lights_punctual"]
    g["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "spot", "intensity": 5, "color": [1, 1, 1],
                                                           "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}}]}}
    g["images"] = [{"uri": "t.png"}]
    g["samplers"] = [{"magFilter": 9729, "minFilter": 9987}]
    g["textures"] = [{"source": 0, "sampler": 0}]
    g["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1], "metallicFactor": 0.5,
                                                "roughnessFactor": 0.2, "baseColorTexture": {"index": 0}},
                       "normalTexture": {"index": 0}, "doubleSided": True}]
    g["meshes"][0]["primitives"][0]["material"] = 0
    # a sparse accessor overriding one position
    g["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                      "values": {"bufferView": 0}}})
    g["meshes"].append({"primitives": [{"attributes": {"POSITION": 2}}]})
    g["nodes"][0]["children"].append(3)
    g["nodes"].append({"mesh": 1})


put("gltf", "rich_external.gltf", json.dumps(gltf("b.bin", rich)))

# An 8x8 baseline JPEG (stbi_write_jpg, quality 50) embedded in a GLB's binary chunk as the base
# colour texture, so the fuzzer reaches stb's JPEG decoder without the asset folder (CI has none).
JPEG = base64.b64decode("/9j/4AAQSkZJRgABAQAAAQABAAD/2wCEABALDA4MChAODQ4SERATGCgaGBYWGDEjJR0oOjM9PDkzODdASFxOQERXRTc4UG1RV19iZ2hnPk1xeXBkeFxlZ2MBERISGBUYLxoaL2NCOEJjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY//AABEIAAgACAMBIgACEQEDEQH/xAGiAAABBQEBAQEBAQAAAAAAAAAAAQIDBAUGBwgJCgsQAAIBAwMCBAMFBQQEAAABfQECAwAEEQUSITFBBhNRYQcicRQygZGhCCNCscEVUtHwJDNicoIJChYXGBkaJSYnKCkqNDU2Nzg5OkNERUZHSElKU1RVVldYWVpjZGVmZ2hpanN0dXZ3eHl6g4SFhoeIiYqSk5SVlpeYmZqio6Slpqeoqaqys7S1tre4ubrCw8TFxsfIycrS09TV1tfY2drh4uPk5ebn6Onq8fLz9PX29/j5+gEAAwEBAQEBAQEBAQAAAAAAAAECAwQFBgcICQoLEQACAQIEBAMEBwUEBAABAncAAQIDEQQFITEGEkFRB2FxEyIygQgUQpGhscEJIzNS8BVictEKFiQ04SXxFxgZGiYnKCkqNTY3ODk6Q0RFRkdISUpTVFVWV1hZWmNkZWZnaGlqc3R1dnd4eXqCg4SFhoeIiYqSk5SVlpeYmZqio6Slpqeoqaqys7S1tre4ubrCw8TFxsfIycrS09TV1tfY2dri4+Tl5ufo6ery8/T19vf4+fr/2gAMAwEAAhEDEQA/AGvHDAFLxxxKspRfMhaBe/HmR8OePTB5IqT7Ra/89LH/AMDJ6d4r/wCRetf+vtf/AEB65OqSJP/Z")


def glb_with_jpeg():
    g = gltf()
    b = BIN + b"\0" * (-len(BIN) % 4)
    g["buffers"][0]["byteLength"] = len(b) + len(JPEG)
    g["bufferViews"].append({"buffer": 0, "byteOffset": len(b), "byteLength": len(JPEG)})
    g["images"] = [{"bufferView": 2, "mimeType": "image/jpeg"}]
    g["textures"] = [{"source": 0}]
    g["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    g["meshes"][0]["primitives"][0]["material"] = 0
    text = json.dumps(g, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    data = b + JPEG + b"\0" * (-len(JPEG) % 4)
    total = 12 + 8 + len(text) + 8 + len(data)
    return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(data), 0x004E4942) + data)


put("gltf", "jpeg_texture.glb", glb_with_jpeg())

# ---- scene descriptions (the harness folder holds a.gltf)
put("scene_description", "default.json", json.dumps({"items": [{"builtin": "default"}]}))
put("scene_description", "composed.json", json.dumps({
    "items": [{"gltf": "a.gltf", "translate": [1, 0, 0], "scale": 2, "rotate_deg": [0, 30, 0]},
              {"builtin": "default"}],
    "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 20, "color": [1, 0.9, 0.8]}],
    "walkthrough": {"yfov_deg": 50, "keys": [{"position": [0, 1, 5], "target": [0, 0, 0]},
                                          {"position": [1, 1, 5], "target": [0, 0, 0]}]}}))
put("scene_description", "assets_var.json", json.dumps({"items": [{"gltf": "${LUSTER_ASSETS_DIR}/a.gltf"}]}))

# ---- constraints
put("constraints", "two.json", json.dumps({"constraints": [{"x": 10.5, "y": 20.5, "h": 2, "eps": 0.001},
                                                           {"x": 100, "y": 5, "h": -1.5}]}))
put("constraints", "empty.json", '{"constraints": []}')


# ---- images: PNG 8/16-bit, uncompressed and ZIP OpenEXR
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)


def png(w, h, depth, ctype, channels):
    bpp = channels * depth // 8
    raw = b""
    for y in range(h):
        row = bytes(((x * 37 + y * 11 + c * 5) & 0xFF) for x in range(w) for c in range(bpp))
        raw += b"\0" + row
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


put("images", "rgb8.png", png(4, 3, 8, 2, 3))
put("images", "rgba8.png", png(3, 2, 8, 6, 4))
put("images", "grey16.png", png(4, 4, 16, 0, 1))
put("images", "rgb16.png", png(2, 2, 16, 2, 3))


def exr(w, h, channels, zip_=False, half=False, value=None):
    def attr(name, typ, data):
        return name.encode() + b"\0" + typ.encode() + b"\0" + struct.pack("<i", len(data)) + data
    ptype = 1 if half else 2  # HALF / FLOAT
    chl = b"".join(c.encode() + b"\0" + struct.pack("<iBBBBii", ptype, 0, 0, 0, 0, 1, 1) for c in sorted(channels)) + b"\0"
    hdr = (attr("channels", "chlist", chl) + attr("compression", "compression", bytes([3 if zip_ else 0])) +
           attr("dataWindow", "box2i", struct.pack("<4i", 0, 0, w - 1, h - 1)) +
           attr("displayWindow", "box2i", struct.pack("<4i", 0, 0, w - 1, h - 1)) +
           attr("lineOrder", "lineOrder", b"\0") + attr("pixelAspectRatio", "float", struct.pack("<f", 1)) +
           attr("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0)) +
           attr("screenWindowWidth", "float", struct.pack("<f", 1)) + b"\0")
    def line(y):
        out = b""
        for ci, name in enumerate(sorted(channels)):
            vals = [value(name, x, y) if value else 0.25 * ((x + y + ci) % 4) for x in range(w)]
            out += b"".join(struct.pack("<e" if half else "<f", v) for v in vals)
        return out
    lines_per_block = 16 if zip_ else 1
    blocks = []
    for y0 in range(0, h, lines_per_block):
        data = b"".join(line(y) for y in range(y0, min(h, y0 + lines_per_block)))
        if zip_:
            # OpenEXR ZIP: split even/odd bytes, delta-predict, deflate.
            t = data[0::2] + data[1::2]
            p = bytearray(t)
            for i in range(len(t) - 1, 0, -1):
                p[i] = (t[i] - t[i - 1] + 128) & 0xFF
            data = zlib.compress(bytes(p))
        blocks.append(struct.pack("<ii", y0, len(data)) + data)
    head = b"\x76\x2f\x31\x01" + struct.pack("<i", 2) + hdr
    offsets, at = [], len(head) + 8 * len(blocks)
    for b in blocks:
        offsets.append(at)
        at += len(b)
    return head + b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(blocks)


put("images", "y_float.exr", exr(3, 2, ["Y"]))
put("images", "rgb_float_zip.exr", exr(4, 3, ["R", "G", "B"], zip_=True))
put("images", "rgba_half.exr", exr(2, 2, ["R", "G", "B", "A"], half=True))

# ---- multi-layer EXR (Blender pass names, tools/convert/layers.h) and --camera-json
def blender_value(name, x, y):
    if name.endswith("Depth.Z") or name == "Z":
        return float("inf") if x == 0 and y == 0 else 2.0 + 0.5 * x  # one sky pixel: +inf is allowed
    if ".Normal." in name:
        return {"X": 0.0, "Y": 0.0, "Z": 1.0}[name[-1]]
    return 0.1 + 0.2 * ((x + 2 * y) % 4)


def blender(passes, layer="ViewLayer."):
    names = [layer + p + "." + c for p in passes for c in "RGB"] + [layer + "Depth.Z"]
    return names


put("layers", "blender_minimal.exr", exr(4, 3, blender(["DiffCol", "DiffDir", "GlossCol", "GlossDir"]), zip_=True,
                                         value=blender_value))
put("layers", "blender_full_half.exr",
    exr(3, 2, blender(["DiffCol", "DiffDir", "DiffInd", "GlossCol", "GlossDir", "GlossInd", "Emit"]) +
        ["ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"], half=True, value=blender_value))
put("layers", "no_layer_prefix.exr", exr(2, 2, blender(["DiffCol", "DiffDir", "GlossCol", "GlossDir"], layer=""),
                                         value=blender_value))
put("camera_json", "rows.json", json.dumps({"world_to_view": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -3], [0, 0, 0, 1]],
                                            "hfov_deg": 60}))
put("camera_json", "flat.json", json.dumps({"world_to_view": [0.9, 0, 0.43, 0, 0, 1, 0, 0, -0.43, 0, 0.9, -5, 0, 0, 0, 1]}))

# ---- dispatch descriptions: the field order fuzz_dispatch.cpp's ByteReader reads
def dispatch(flags, ss, form, w, h, conv, constraints, mode, spec, enc, dbg=0):
    b = bytes([flags, ss, form]) + struct.pack("<HH", w, h) + bytes(8)  # 8 images: declared format, right size
    b += bytes([0, 16, 8]) + bytes([conv]) + bytes([0]) + bytes([16, 3])  # layout, fy, near, convention, no edits, b, z_c
    b += bytes([0, len(constraints)]) + b"".join(struct.pack("<4f", *c) for c in constraints)
    return b + bytes([mode, 8, spec, enc, 0, dbg])


put("dispatch", "small_ctx_stereo_pair", dispatch(0, 0, 1, 32, 32, 0, [(10.5, 5.5, 2, 1e-3), (3, 3, -1, 0.1)], 2, 1, 0))
put("dispatch", "large_ctx_supersampled_sbs", dispatch(1, 1, 2, 256, 128, 1, [], 1, 0, 1, dbg=1))
put("dispatch", "small_ctx_layers_fast", dispatch(0, 0, 0, 64, 48, 0, [], 0, 1, 0))

# ---- environment: Radiance .hdr (RGBE), run-length encoded (runs and dumps) and flat
def hdr_header(w, h):
    return b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w)


def hdr_rle(w, h):
    out = hdr_header(w, h)
    for y in range(h):
        out += bytes([2, 2, w >> 8, w & 255])
        for c in range(4):
            vals = [128 + (x * 7 + y * 3 + c) % 100 if c < 3 else 129 for x in range(w)]
            x = 0
            while x < w:  # a run where 3+ values repeat (the exponent channel), else a dump
                n = 1
                while x + n < w and n < 127 and vals[x + n] == vals[x]:
                    n += 1
                if n >= 3:
                    out += bytes([128 + n, vals[x]])
                else:
                    n = min(128, w - x)
                    out += bytes([n]) + bytes(vals[x:x + n])
                x += n
    return out


put("environment", "rle_16x8.hdr", hdr_rle(16, 8))
put("environment", "flat_16x8.hdr", hdr_header(16, 8) + bytes([200, 100, 50, 130]) * (16 * 8))
put("environment", "rgb_16x8.exr", exr(16, 8, ["B", "G", "R"]))
put("environment", "rgb_half_zip_16x8.exr", exr(16, 8, ["B", "G", "R"], zip_=True, half=True))
