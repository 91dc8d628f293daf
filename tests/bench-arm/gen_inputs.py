#!/usr/bin/env python3
"""The ARM cost probe's fixed inputs, made at build time (the core reads neither PNG nor YAML).

  gen_inputs.py --source DIR --header OUT.h --frames DIR

writes OUT.h (the marathon colours, the pro5000 camera, the hit2 library's planner table and
its `forward` motion's keyframes, as C++ initialisers) and, into --frames, every marathon frame
of tests/data/images as raw RGB24 and YUYV at 640x480 and 320x240: image{N}_{W}x{H}.{rgb,yuyv}.
The frames are made as the host vision benchmark (tests/bench/vision) makes them: 320x240 by
OpenCV's INTER_AREA (the rounded mean of each 2 x 2), YUYV by BT.601 limited range with the
chroma from the pixel pair's mean, rounded half to even as cv::saturate_cast.
"""
import argparse
import math
import os
import struct
import sys
import zlib

import yaml

IMAGES = ["0", "560", "740", "900"]
SIZES = [(640, 480), (320, 240)]


def fail(msg):
    print(f"gen_inputs.py: {msg}", file=sys.stderr)
    sys.exit(1)


def read_png_rgb(path):
    """8-bit RGB, non-interlaced PNG -> (width, height, bytearray of rows)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    pos, idat, width = 8, bytearray(), 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype != 2 or interlace != 0:
                fail(f"{path}: only 8-bit RGB non-interlaced PNGs are read")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(bytes(idat))
    stride = 3 * width
    out = bytearray(stride * height)
    prev = bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(3, stride):
                line[i] = (line[i] + line[i - 3]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - 3] if i >= 3 else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - 3] if i >= 3 else 0
                b = prev[i]
                c = prev[i - 3] if i >= 3 else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        elif f != 0:
            fail(f"{path}: bad filter {f} in row {y}")
        out[y * stride:(y + 1) * stride] = line
        prev = line
    return width, height, out


def halve(width, height, rgb):
    """INTER_AREA at exactly half size: (a + b + c + d + 2) >> 2 per channel."""
    w2, h2 = width // 2, height // 2
    out = bytearray(w2 * h2 * 3)
    s = 3 * width
    for y in range(h2):
        r0, r1 = 2 * y * s, (2 * y + 1) * s
        for x in range(w2):
            for c in range(3):
                i = 6 * x + c
                out[(y * w2 + x) * 3 + c] = (rgb[r0 + i] + rgb[r0 + i + 3] + rgb[r1 + i] +
                                             rgb[r1 + i + 3] + 2) >> 2
    return out


def sat(v):
    return max(0, min(255, round(v)))


def to_yuyv(width, height, rgb):
    out = bytearray(width * height * 2)
    for p in range(0, width * height, 2):
        r0, g0, b0, r1, g1, b1 = rgb[3 * p:3 * p + 6]
        r, g, b = (r0 + r1) / 2.0, (g0 + g1) / 2.0, (b0 + b1) / 2.0
        o = 2 * p
        out[o] = sat(16 + 0.257 * r0 + 0.504 * g0 + 0.098 * b0)
        out[o + 1] = sat(128 - 0.148 * r - 0.291 * g + 0.439 * b)
        out[o + 2] = sat(16 + 0.257 * r1 + 0.504 * g1 + 0.098 * b1)
        out[o + 3] = sat(128 + 0.439 * r - 0.368 * g - 0.071 * b)
    return out


def write_if_changed(path, data):
    if os.path.exists(path) and open(path, "rb").read() == data:
        return
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def f32(v):
    """A C++ float literal that parses to the float nearest `v` (as the host's loaders)."""
    x = struct.unpack("<f", struct.pack("<f", float(v)))[0]
    return repr(x) + "f" if math.isfinite(x) else fail(f"non-finite value {v}")


def box(b):
    return "{%d, %d, %d, %d, %d, %d}" % (b["h"][0], b["h"][1], b["s"][0], b["s"][1], b["i"][0],
                                         b["i"][1])


def colors_cpp(path):
    doc = yaml.safe_load(open(path))
    lines = [f"// {os.path.basename(path)}, as host::load_color_config reads it."]
    lines.append("inline vision::ColorConfig marathon_colors() {")
    lines.append("  vision::ColorConfig c;")
    lines.append(f"  c.connectivity = vision::Connectivity::k{'Eight' if doc['connectivity'] == 8 else 'Four'};")
    lines.append(f"  c.min_blob = {int(doc['min_blob'])};")
    for r, (n, lam) in enumerate(doc["lambda_table"]):
        lines.append(f"  c.lambda_table[{r}] = {{{int(n)}, {f32(lam)}}};")
    lines.append(f"  c.lambda_rows = {len(doc['lambda_table'])};")
    for j, col in enumerate(doc["colors"]):
        kind = "kAchromatic" if col.get("kind") == "achromatic" else "kChromatic"
        gated = "gate_a" in col
        milli = int(math.floor(float(col.get("gate_a", 0)) * 1000.0 + 0.5))
        seed, grow = (col["box"], col["box"]) if "box" in col else (col["seed"], col["grow"])
        lines.append(f"  c.colors[{j}] = {{vision::HsiBox{box(seed)}, vision::HsiBox{box(grow)}, "
                     f"vision::ColorKind::{kind}, {'true' if gated else 'false'}, {milli}}};  "
                     f"// {col['name']}")
    lines.append(f"  c.color_count = {len(doc['colors'])};")
    lines.append("  return c;")
    lines.append("}")
    names = [c["name"] for c in doc["colors"]]
    for want in ("line", "marker_dark", "marker_light"):
        if want not in names:
            fail(f"{path}: colors: no '{want}' colour")
        lines.append(f"inline constexpr std::uint8_t kColor_{want} = {names.index(want)};")
    return lines


def camera_cpp(path):
    c = yaml.safe_load(open(path))
    m = c["mount"]
    return [
        f"// {os.path.basename(path)} at its own size.",
        "struct BenchCamera {",
        "  int width_px; int height_px; float fx_px, fy_px, cx_px, cy_px;",
        "  float x_m, y_m, height_m, yaw_deg, pitch_down_deg, roll_deg;",
        "};",
        f"inline constexpr BenchCamera kCamera = {{{int(c['width_px'])}, {int(c['height_px'])}, "
        f"{f32(c['fx_px'])}, {f32(c['fy_px'])}, {f32(c['cx_px'])}, {f32(c['cy_px'])}, "
        f"{f32(m['x_m'])}, {f32(m['y_m'])}, {f32(m['height_m'])}, {f32(m['yaw_deg'])}, "
        f"{f32(m['pitch_down_deg'])}, {f32(m['roll_deg'])}}};",
    ]


def motions_cpp(path):
    doc = yaml.safe_load(open(path))
    motions = doc["motions"]
    lines = [f"// {os.path.basename(path)}'s planner table as host::load_marathon_library makes it",
             "// (the measured displacement where there is one).",
             f"inline constexpr std::size_t kMotionCount = {len(motions)};",
             "inline constexpr const char* kMotionNames[kMotionCount] = {"]
    lines += [f'    "{m["name"]}",' for m in motions]
    lines.append("};")
    lines.append("inline constexpr planner::BasicMotion kMotionTable[kMotionCount] = {")
    for m in motions:
        d = m.get("measured") or m["displacement"]
        if m.get("energy") is None:
            fail(f"{path}: {m['name']}: energy not measured")
        theta = float(d["dtheta_deg"]) * math.pi / 180.0
        lines.append(f"    {{{f32(d['dx'])}, {f32(d['dy'])}, {f32(theta)}, "
                     f"{f32(m['duration_s'])}, {f32(m['energy'])}}},  // {m['name']}")
    lines.append("};")
    fwd = next((m for m in motions if m["name"] == "forward"), None)
    if fwd is None:
        fail(f"{path}: no 'forward' motion")
    if doc.get("joints") is None or len(doc["joints"]) != 24:
        fail(f"{path}: joints: expected 24 names")
    lines.append("// The `forward` motion's keyframes, columns in the file's joint order.")
    lines.append(f"inline constexpr float kForwardDuration_s = {f32(fwd['duration_s'])};")
    lines.append(f"inline constexpr std::size_t kForwardKeyframes = {len(fwd['keyframes'])};")
    lines.append("inline constexpr float kForwardKeyframe[kForwardKeyframes][25] = {")
    for k in fwd["keyframes"]:
        lines.append("    {" + ", ".join([f32(k["t"])] + [f32(q) for q in k["q_rad"]]) + "},")
    lines.append("};")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True, help="the project's source directory")
    ap.add_argument("--header", required=True)
    ap.add_argument("--frames", required=True)
    a = ap.parse_args()
    os.makedirs(a.frames, exist_ok=True)
    for n in IMAGES:
        path = os.path.join(a.source, "tests/data/images", f"fira-marathon_image{n}.png")
        w, h, rgb = read_png_rgb(path)
        if (w, h) != SIZES[0]:
            fail(f"{path}: expected 640x480, got {w}x{h}")
        for sw, sh in SIZES:
            if sw != w:
                rgb, w, h = halve(w, h, rgb), sw, sh
            stem = os.path.join(a.frames, f"image{n}_{w}x{h}")
            write_if_changed(stem + ".rgb", bytes(rgb))
            write_if_changed(stem + ".yuyv", bytes(to_yuyv(w, h, rgb)))
    lines = ["// Generated by tests/bench-arm/gen_inputs.py: do not edit.", "#pragma once", "",
             "#include <cstddef>", "#include <cstdint>", "",
             '#include "stride/planner/local_planner.h"', '#include "stride/vision/color_table.h"',
             "", "namespace stride::bench_arm {", ""]
    lines += colors_cpp(os.path.join(a.source, "data/colors/marathon.yaml")) + [""]
    lines += camera_cpp(os.path.join(a.source, "data/cameras/pro5000.yaml")) + [""]
    lines += motions_cpp(os.path.join(a.source, "data/motions/hit2_standing.yaml")) + [""]
    lines += ["}  // namespace stride::bench_arm", ""]
    write_if_changed(a.header, "\n".join(lines).encode())


if __name__ == "__main__":
    main()
