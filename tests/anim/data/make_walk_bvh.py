#!/usr/bin/env python3
"""Writes walk.bvh: a one-second walk cycle in place (30 fps, 31 frames), made up for the
tests and the docs, on a CMU-like skeleton in centimetres (T-pose rest, feet on y = 0 when
the hips are at 95). Usage: make_walk_bvh.py > walk.bvh"""
import math

# name, offset, channels, children; None children = End Site offset instead
ROT = "Zrotation Xrotation Yrotation"
def leg(side, x):
    return (f"{side}UpLeg", (x, -5, 0), ROT, [
        (f"{side}Leg", (0, -42, 0), ROT, [
            (f"{side}Foot", (0, -43, 0), ROT, [
                (f"{side}ToeBase", (0, -5, 13), ROT, (0, 0, 5))])])])
def arm(side, x):
    return (f"{side}Shoulder", (4 * x, 18, 0), ROT, [
        (f"{side}Arm", (13 * x, 0, 0), ROT, [
            (f"{side}ForeArm", (28 * x, 0, 0), ROT, [
                (f"{side}Hand", (25 * x, 0, 0), ROT, (15 * x, 0, 0))])])])
SKELETON = ("Hips", (0, 0, 0), "Xposition Yposition Zposition " + ROT, [
    leg("Left", 9), leg("Right", -9),
    ("Spine", (0, 10, 0), ROT, [
        ("Spine1", (0, 15, 0), ROT, [
            ("Neck", (0, 22, 0), ROT, [("Head", (0, 10, 0), ROT, (0, 18, 0))]),
            arm("Left", 1), arm("Right", -1)])])])

def channels(name, phase):
    """This joint's channel values (degrees, centimetres) at phase 0..2pi."""
    s, c = math.sin(phase), math.cos(phase)
    knee = lambda p: 5 + 55 * max(0.0, math.sin(p + 1.3)) ** 2
    table = {
        "Hips": [0, 95 + 1.5 * math.cos(2 * phase), 0, 0, 3, 6 * s],
        "LeftUpLeg": [0, -28 * s, 0], "RightUpLeg": [0, 28 * s, 0],
        "LeftLeg": [0, knee(phase), 0], "RightLeg": [0, knee(phase + math.pi), 0],
        "LeftFoot": [0, -10 * c, 0], "RightFoot": [0, 10 * c, 0],
        "Spine": [0, 2, -4 * s], "Spine1": [0, 2, -4 * s], "Neck": [0, -3, 3 * s],
        "LeftArm": [-72, 22 * s, 0], "RightArm": [72, -22 * s, 0],
        "LeftForeArm": [0, 0, -(18 + 12 * max(0.0, s))], "RightForeArm": [0, 0, 18 + 12 * max(0.0, -s)],
    }
    return table.get(name, [0, 0, 0])

def hierarchy(node, depth, order, out):
    name, offset, chans, children = node
    pad = "  " * depth
    out.append(f"{pad}{'ROOT' if depth == 0 else 'JOINT'} {name}")
    out.append(pad + "{")
    out.append(f"{pad}  OFFSET {offset[0]:g} {offset[1]:g} {offset[2]:g}")
    out.append(f"{pad}  CHANNELS {len(chans.split())} {chans}")
    order.append(name)
    if isinstance(children, list):
        for child in children:
            hierarchy(child, depth + 1, order, out)
    else:
        out += [f"{pad}  End Site", pad + "  {", f"{pad}    OFFSET {children[0]:g} {children[1]:g} {children[2]:g}", pad + "  }"]
    out.append(pad + "}")

lines, order = ["HIERARCHY"], []
hierarchy(SKELETON, 0, order, lines)
frames = 31
lines += ["MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"]
for k in range(frames):
    phase = 2 * math.pi * k / (frames - 1)
    lines.append(" ".join(f"{v:.4f}" for name in order for v in channels(name, phase)))
print("\n".join(lines))
