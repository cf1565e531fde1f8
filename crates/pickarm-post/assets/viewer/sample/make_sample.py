#!/usr/bin/env python3
"""Sample data and a test page for the pickarm 3-D viewer.

    python3 sample/make_sample.py                      # sample.html from scene.json
    python3 sample/make_sample.py --pickarm BIN        # also regenerate scene.json

sample.html is assembled the way report.html embeds the viewer (see ../README.md):
the host div, the scene JSON in <script type="application/json" id="pickarm-scene">,
viewer.css in <style>, viewer.bundle.js in <script>. Nothing is loaded from outside.

With --pickarm, scene.json is rebuilt from the pickarm binary's own output for the
built-in eggplant arm (`animate`, `simulate`, `fk --frames --json`, `model`):
  * mechanism.glb, written Z-up by today's `animate`, is converted to Y-up natively
    (root node poses and their animation channels premultiplied by the Z-up -> Y-up
    rotation; meshes stay in their body frames), as the Rust side will export it;
  * joints: joint i of the standard D-H arm turns about z of frame i-1 (fk frames, mm);
  * bodies: glb nodes; the k-th animated node is moved by joint k (checked against the
    animation by forward kinematics, the same product of exponentials as the viewer);
  * trace: mark_21 from results.csv; workspace: a section of the gripper point sampled
    here over the shoulder/elbow/wrist limits; picking: a few made-up plants and fruit.
Standard library only.
"""
import argparse
import base64
import csv
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
VIEWER = os.path.dirname(HERE)

# ---------------------------------------------------------------------------------------
# small math (lists, no numpy)

S = math.sqrt(0.5)
Q_ZUP_TO_YUP = (-S, 0.0, 0.0, S)  # rotation -90 deg about x: (x, y, z) -> (x, z, -y)


def yup(p):
    return [p[0], p[2], -p[1]]


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def qrot(q, v):
    x, y, z, w = q
    # v' = v + 2w (q x v) + 2 q x (q x v)
    cx = y * v[2] - z * v[1]
    cy = z * v[0] - x * v[2]
    cz = x * v[1] - y * v[0]
    ccx = y * cz - z * cy
    ccy = z * cx - x * cz
    ccz = x * cy - y * cx
    return [v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz)]


def qaxis(axis, angle):
    s = math.sin(angle / 2)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


# a rigid pose is (q, t): x -> q x + t
def pmul(a, b):
    return (qmul(a[0], b[0]), [u + v for u, v in zip(qrot(a[0], b[1]), a[1])])


def joint_motion(j, q):
    if j["type"] == "prismatic":
        return ((0.0, 0.0, 0.0, 1.0), [a * q for a in j["axis"]])
    r = qaxis(j["axis"], q)
    p = j["point"]
    rp = qrot(r, p)
    return (r, [p[i] - rp[i] for i in range(3)])


def fk(joints, body, q):
    pose = ((0.0, 0.0, 0.0, 1.0), [0.0, 0.0, 0.0])
    for j in range(body["joint"] + 1):
        pose = pmul(pose, joint_motion(joints[j], q[j]))
    ref = body["reference"]
    return pmul(pose, (tuple(ref["rotation"]), ref["translation"]))


def qangle(a, b):
    d = abs(sum(x * y for x, y in zip(a, b)))
    return 2 * math.acos(min(1.0, d))


# ---------------------------------------------------------------------------------------
# glb


def read_glb(path):
    b = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", b, 0)
    assert magic == 0x46546C67 and version == 2, "not a glTF 2.0 binary"
    off = 12
    js = binary = None
    while off < length:
        clen, ctype = struct.unpack_from("<II", b, off)
        data = b[off + 8 : off + 8 + clen]
        if ctype == 0x4E4F534A:
            js = json.loads(data)
        elif ctype == 0x004E4942:
            binary = bytearray(data)
        off += 8 + clen
    return js, binary


def write_glb(js, binary):
    j = json.dumps(js, separators=(",", ":")).encode()
    j += b" " * (-len(j) % 4)
    binary = bytes(binary) + b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(j) + 8 + len(binary)
    return (
        struct.pack("<III", 0x46546C67, 2, total)
        + struct.pack("<II", len(j), 0x4E4F534A)
        + j
        + struct.pack("<II", len(binary), 0x004E4942)
        + binary
    )


def accessor_floats(js, binary, index):
    """(offsets, count, n) of a float accessor: offset of each element's first float."""
    a = js["accessors"][index]
    assert a["componentType"] == 5126, "only float accessors"
    n = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    bv = js["bufferViews"][a["bufferView"]]
    base = bv.get("byteOffset", 0) + a.get("byteOffset", 0)
    stride = bv.get("byteStride", 4 * n)
    return [base + i * stride for i in range(a["count"])], n


def get_vecs(js, binary, index):
    offs, n = accessor_floats(js, binary, index)
    return [list(struct.unpack_from(f"<{n}f", binary, o)) for o in offs]


def set_vecs(js, binary, index, vecs):
    offs, n = accessor_floats(js, binary, index)
    for o, v in zip(offs, vecs):
        struct.pack_into(f"<{n}f", binary, o, *v)
    a = js["accessors"][index]
    if "min" in a or "max" in a:
        a["min"] = [min(v[i] for v in vecs) for i in range(n)]
        a["max"] = [max(v[i] for v in vecs) for i in range(n)]


def glb_to_yup(js, binary):
    """Premultiply every root node's pose, and its animation, by the Z-up -> Y-up turn."""
    scene = js["scenes"][js.get("scene", 0)]
    roots = set(scene["nodes"])
    for i in roots:
        node = js["nodes"][i]
        assert "matrix" not in node, "matrix nodes are not handled"
        node["translation"] = yup(node.get("translation", [0, 0, 0]))
        node["rotation"] = list(qmul(Q_ZUP_TO_YUP, node.get("rotation", [0, 0, 0, 1])))
    done = set()
    for anim in js.get("animations", []):
        for ch in anim["channels"]:
            node = ch["target"].get("node")
            path = ch["target"]["path"]
            out = anim["samplers"][ch["sampler"]]["output"]
            if node not in roots or out in done:
                continue
            if path == "translation":
                set_vecs(js, binary, out, [yup(v) for v in get_vecs(js, binary, out)])
            elif path == "rotation":
                set_vecs(js, binary, out, [list(qmul(Q_ZUP_TO_YUP, v)) for v in get_vecs(js, binary, out)])
            else:
                continue
            done.add(out)
    js["asset"]["generator"] = js["asset"].get("generator", "") + " (Y-up by make_sample.py)"


# ---------------------------------------------------------------------------------------
# scene from pickarm's output


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def build_scene(pickarm):
    tmp = tempfile.mkdtemp(prefix="pickarm-viewer-sample-")
    run([pickarm, "animate", "--out", tmp, "--width", "64", "--height", "48", "--fps", "2"])
    run([pickarm, "simulate", "--out", tmp])
    frames = json.loads(run([pickarm, "fk", "--frames", "--json", "--joints", "0,0,0,0"]))
    model = tomllib.loads(run([pickarm, "model", "eggplant"]))
    assert model["units"]["length"] == "mm" and model["units"]["angle"] == "deg"
    mm = 0.001

    js, binary = read_glb(os.path.join(tmp, "mechanism.glb"))
    glb_to_yup(js, binary)
    glb = write_glb(js, binary)

    # results.csv: times, joint values, the marker trace
    rows = list(csv.reader(open(os.path.join(tmp, "results.csv"))))
    head, rows = rows[0], [[float(v) for v in r] for r in rows[1:]]
    col = {h: i for i, h in enumerate(head)}
    times = [r[col["time [s]"]] for r in rows]

    # joints from the D-H frames at the reference configuration
    links = model["robot"]["links"]
    fr = frames["frames"]
    joints = []
    for i, link in enumerate(links):
        m = fr[i]["matrix"]  # frame i-1 (fr[0] is the base frame)
        axis = yup([m[0][2], m[1][2], m[2][2]])
        point = yup([m[0][3] * mm, m[1][3] * mm, m[2][3] * mm])
        if link["type"] == "revolute":
            lim = [math.radians(v) for v in link["limits"]] if "limits" in link else None
            vals = [math.radians(r[col[f"{link['name']}.displacement [deg]"]]) for r in rows]
        else:
            lim = [v * mm for v in link["limits"]] if "limits" in link else None
            vals = [r[col[f"{link['name']}.displacement [mm]"]] * mm for r in rows]
        joints.append({"name": link["name"], "type": link["type"], "axis": axis, "point": point, "limits": lim, "values": vals})

    # bodies: glb nodes; the k-th animated node is moved by joint k
    anim = next(a for a in js["animations"] if a["name"] == "simulation")
    animated = []
    for ch in anim["channels"]:
        n = ch["target"]["node"]
        if n not in animated:
            animated.append(n)
    bodies = []
    for i, node in enumerate(js["nodes"]):
        joint = animated.index(i) if i in animated else -1
        bodies.append({"node": node["name"], "joint": joint, "reference": {"translation": node["translation"], "rotation": node["rotation"]}})

    # check: FK(values(t)) against the (converted) animation at every sample
    anim_times = get_vecs(js, binary, anim["samplers"][0]["input"])
    assert len(anim_times) == len(times) and all(abs(a[0] - b) < 1e-5 for a, b in zip(anim_times, times))
    worst_p = worst_r = 0.0
    for ch in anim["channels"]:
        body = next(b for b in bodies if b["node"] == js["nodes"][ch["target"]["node"]]["name"])
        track = get_vecs(js, binary, anim["samplers"][ch["sampler"]]["output"])
        for k, v in enumerate(track):
            pose = fk(joints, body, [j["values"][k] for j in joints])
            if ch["target"]["path"] == "translation":
                worst_p = max(worst_p, math.dist(pose[1], v))
            else:
                worst_r = max(worst_r, qangle(pose[0], v))
    print(f"FK vs glb animation: worst position {worst_p * 1000:.4f} mm, worst rotation {math.degrees(worst_r):.4f} deg", file=sys.stderr)

    trace = [yup([r[col["mark_21.x [mm]"]] * mm, r[col["mark_21.y [mm]"]] * mm, r[col["mark_21.z [mm]"]] * mm]) for r in rows]

    # workspace: section of the gripper point (tool origin) at waist angle 0
    tool = yup([v * mm for v in frames["tool"]["position"]])
    tip = {"node": "tip", "joint": len(joints) - 1, "reference": {"translation": tool, "rotation": [0, 0, 0, 1]}}
    cell = 0.02
    occ = set()
    n = 48
    rng = [j["limits"] or [-math.pi, math.pi] for j in joints]
    for a in range(n + 1):
        for b in range(n + 1):
            for c in range(n + 1):
                q = [0.0] + [lo + (hi - lo) * s / n for (lo, hi), s in zip(rng[1:], (a, b, c))]
                p = fk(joints, tip, q)[1]
                occ.add((math.floor(p[0] / cell), math.floor(p[1] / cell)))
    cells = []
    for h in sorted({k[1] for k in occ}):
        rs = sorted(k[0] for k in occ if k[1] == h)
        start = prev = rs[0]
        for r in rs[1:] + [None]:
            if r is not None and r == prev + 1:
                prev = r
                continue
            cells.append([round(start * cell, 4), round(h * cell, 4), round((prev + 1) * cell, 4), round((h + 1) * cell, 4)])
            if r is not None:
                start = prev = r
    workspace = {"kind": "revolved", "origin": [0.0, 0.0, 0.0], "direction": [1.0, 0.0, 0.0], "cells": cells}

    # picking: made-up fruit on the trace where it is above the floor, two that are not
    def at(t):
        k = min(range(len(times)), key=lambda i: abs(times[i] - t))
        return trace[k]

    fruits, plants = [], []
    for i, t in enumerate([0.2, 1.9, 2.1, 4.0]):
        p = at(t)
        fruits.append({"id": f"f{i + 1}", "position": [round(v, 4) for v in p], "radius": 0.03, "picked_at": t, "outcome": "picked"})
    fruits.append({"id": "f5", "position": [1.05, 0.55, -0.25], "radius": 0.035, "picked_at": None, "outcome": "unreachable"})
    fruits.append({"id": "f6", "position": [-0.2, 0.45, 0.75], "radius": 0.03, "picked_at": None, "outcome": "skipped"})
    for f in fruits:
        x, y, z = f["position"]
        plants.append({"base": [round(x + 0.06, 4), 0.0, round(z, 4)], "height": round(y + 0.15, 4), "radius": 0.008})
    picking = {"plants": plants, "fruits": fruits, "bins": [{"position": [-0.45, 0.1, 0.35], "size": [0.3, 0.2, 0.25]}]}

    r6 = lambda v: round(v, 6)
    for j in joints:
        j["axis"] = [r6(v) for v in j["axis"]]
        j["point"] = [r6(v) for v in j["point"]]
        j["values"] = [r6(v) for v in j["values"]]
    return {
        "title": model["name"],
        "length_unit": "mm",
        "length_scale": 1000.0,
        "angle_unit": "deg",
        "glb": base64.b64encode(glb).decode(),
        "times": [r6(t) for t in times],
        "joints": joints,
        "bodies": bodies,
        "trace": [[r6(v) for v in p] for p in trace],
        "workspace": workspace,
        "picking": picking,
        "floor": 0.0,
    }


# ---------------------------------------------------------------------------------------
# the page, assembled as the report does


def script_json(obj):
    # JSON inside <script>: "</" must not appear ("<\/" is the same JSON string)
    return json.dumps(obj, separators=(",", ":")).replace("</", "<\\/")


def make_page(scene):
    css = open(os.path.join(VIEWER, "viewer.css"), encoding="utf-8").read()
    js = open(os.path.join(VIEWER, "viewer.bundle.js"), encoding="utf-8").read()
    assert "</script" not in js.lower() and "</style" not in css.lower()
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>pickarm viewer sample: {scene.get('title', '')}</title>
<style>
body {{ margin: 0 auto; padding: 12px; max-width: 1100px; font: 15px/1.5 system-ui, sans-serif; color: #1d2330; }}
</style>
</head>
<body>
<h1>pickarm 3-D viewer: sample</h1>
<p>The eggplant arm's simulation, as <code>report.html</code> will embed it.</p>
<div id="pickarm-viewer" class="pickarm-viewer"></div>
<script type="application/json" id="pickarm-scene">{script_json(scene)}</script>
<style>{css}</style>
<script>{js}</script>
<p>Text after the viewer.</p>
</body>
</html>
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pickarm", help="pickarm binary: regenerate scene.json from its output")
    ap.add_argument("--scene", default=os.path.join(HERE, "scene.json"))
    ap.add_argument("--out", default=os.path.join(HERE, "sample.html"))
    args = ap.parse_args()
    if args.pickarm:
        scene = build_scene(args.pickarm)
        with open(args.scene, "w") as f:
            json.dump(scene, f, separators=(",", ":"))
            f.write("\n")
        print(f"wrote {args.scene}", file=sys.stderr)
    scene = json.load(open(args.scene))
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(make_page(scene))
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
