# A 1000x1000-vertex skinned grid as .glb (1M vertices, ~2M triangles, two joints), for
# `marionette bench load` and the memory figure in docs/performance.md:
#   python3 bench/make_big_glb.py /tmp/big.glb
import struct, json, sys, array
n = 1000
pos = array.array('f'); joints = array.array('B'); weights = array.array('f'); idx = array.array('I')
for j in range(n):
    for i in range(n):
        y = j / (n - 1)
        pos.extend((i / (n - 1), y, 0.0))
        joints.extend((0, 1, 0, 0))
        weights.extend((1.0 - y, y, 0.0, 0.0))
for j in range(n - 1):
    for i in range(n - 1):
        a = j * n + i
        idx.extend((a, a + 1, a + n, a + 1, a + n + 1, a + n))
ibm = array.array('f', [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1,  1,0,0,0, 0,1,0,0, 0,0,1,0, 0,-0.5,0,1])
chunks = [pos.tobytes(), joints.tobytes(), weights.tobytes(), idx.tobytes(), ibm.tobytes()]
views, off, blob = [], 0, b''
for c in chunks:
    views.append({"buffer": 0, "byteOffset": off, "byteLength": len(c)}); blob += c; off += len(c)
    pad = (-off) % 4; blob += b'\0' * pad; off += pad
views[0]["target"] = views[1]["target"] = views[2]["target"] = 34962; views[3]["target"] = 34963
N = n * n
doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 2]}],
       "nodes": [{"name": "root", "children": [1]}, {"name": "top", "translation": [0, 0.5, 0]}, {"name": "grid", "mesh": 0, "skin": 0}],
       "skins": [{"joints": [0, 1], "inverseBindMatrices": 4}],
       "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}, "indices": 3}]}],
       "buffers": [{"byteLength": len(blob)}], "bufferViews": views,
       "accessors": [{"bufferView": 0, "componentType": 5126, "count": N, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                     {"bufferView": 1, "componentType": 5121, "count": N, "type": "VEC4"},
                     {"bufferView": 2, "componentType": 5126, "count": N, "type": "VEC4"},
                     {"bufferView": 3, "componentType": 5125, "count": len(idx), "type": "SCALAR"},
                     {"bufferView": 4, "componentType": 5126, "count": 2, "type": "MAT4"}]}
js = json.dumps(doc).encode(); js += b' ' * ((-len(js)) % 4)
out = open(sys.argv[1], 'wb')
total = 12 + 8 + len(js) + 8 + len(blob)
out.write(struct.pack('<III', 0x46546C67, 2, total)); out.write(struct.pack('<II', len(js), 0x4E4F534A)); out.write(js)
out.write(struct.pack('<II', len(blob), 0x004E4942)); out.write(blob)
