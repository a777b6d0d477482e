"""The effect animator (Examples/Python/effect_animator.py) driven by recorded interaction
(vtkInteractorEventRecorder logs, under Xvfb): add a sphere effect by key, drag it, keyframe
it at two frames, save; the scene document holds the moved effect and its keys; the saved
drawing is byte for byte what `illustrate render --effects` draws from the document, and
`illustrate animate` draws its frames; the keys for blend, attribute, hidden lines, style,
selection and deletion change what they name; a saved document loads back.
    TestEffectAnimator.py ANIMATOR.py ILLUSTRATE FOOT_BONES.ply OUT_DIR
"""
import json
import os
import subprocess
import sys

animator, illustrate, mesh, out = sys.argv[1:5]
os.makedirs(out, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("CHECK failed:", what)


def key(sym, code, x=300, y=320):
    return "KeyPressEvent %d %d 0 %d 1 %s" % (x, y, code, sym)


def drag(x0, x1, y=320):
    events = ["MouseMoveEvent %d %d 0 0 0 0" % (x0, y), "LeftButtonPressEvent %d %d 0 0 0 0" % (x0, y)]
    for k in range(1, 5):
        events.append("MouseMoveEvent %d %d 0 0 0 0" % (x0 + (x1 - x0) * k // 4, y))
    return events + ["LeftButtonReleaseEvent %d %d 0 0 0 0" % (x1, y)]


def run(name, events, *extra):
    log = os.path.join(out, name + ".log")
    open(log, "w").write("# StreamVersion 1.1\n" + "\n".join(events) + "\n")
    prefix = os.path.join(out, name)
    for ext in (".json", ".svg"):
        if os.path.exists(prefix + ext):
            os.remove(prefix + ext)
    p = subprocess.run([sys.executable, animator, mesh, "--out", prefix, "--replay", log, *extra],
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 0, "%s: the animator runs (%s)" % (name, p.stderr[-500:]))
    doc = json.load(open(prefix + ".json")) if os.path.exists(prefix + ".json") else {}
    return prefix, doc


# Add a sphere (1) at the model's middle (the left view's centre), drag it right, keyframe
# (k), three frames on (]), drag it left, keyframe, save (w).
events = [key("1", 49)] + drag(300, 360) + [key("k", 107)] + [key("bracketright", 93)] * 3 + \
    drag(360, 270) + [key("k", 107), key("w", 119)]
prefix, doc = run("drag", events, "--screenshot", os.path.join(out, "animator.png"))
children = doc.get("effects", {}).get("children", [])
sphere = children[0] if children else {}
check(len(children) == 1 and sphere.get("type") == "sphere" and sphere.get("name") == "sphere1",
      "one sphere effect, named sphere1 (%r)" % children)
tracks = {t["target"]: t for t in doc.get("animation", {}).get("tracks", [])}
centre = tracks.get("effects.sphere1.center", {}).get("keys", [])
check(len(centre) == 2 and centre[0]["time"] == 0 and abs(centre[1]["time"] - 0.25) < 1e-9,
      "two keys of the centre, at frames 0 and 3 (%r)" % centre)
if len(centre) == 2:
    check(centre[0]["value"][0] > 0.3 and centre[1]["value"][0] < centre[0]["value"][0] - 0.5,
          "the keys hold the dragged positions, right then left (%r)" % [k["value"] for k in centre])
    check(abs(sphere.get("center", [0])[0] - centre[1]["value"][0]) < 1e-9,
          "the effect is where it was last dragged")
redraw = os.path.join(out, "redraw.svg")
p = subprocess.run([illustrate, "render", mesh, "--effects", prefix + ".json", "-o", redraw, "-q"],
                   capture_output=True, text=True)
check(p.returncode == 0 and os.path.exists(prefix + ".svg") and
      open(prefix + ".svg", "rb").read() == open(redraw, "rb").read(),
      "the saved drawing is what illustrate draws from the saved document, byte for byte (%s)" % p.stderr)
frames = os.path.join(out, "frame_%02d.svg")
p = subprocess.run([illustrate, "animate", mesh, prefix + ".json", "-o", frames, "-q"],
                   capture_output=True, text=True)
check(p.returncode == 0 and os.path.exists(frames % 24) and
      open(frames % 0, "rb").read() != open(frames % 3, "rb").read(),
      "illustrate animate draws the keyed frames, the sphere moving (%s)" % p.stderr)

# The other keys: a box (2), the blend (b: max -> min), the box's attribute (a: Width ->
# Saturation), hidden lines (h: dashed -> faint), a style (y), select the sphere (Tab)
# and delete it (x).
# The f_P(1) slider (left view, 0.55 to 0.9 of its width, 0.33 of its height: display y
# from the bottom) clicked at its middle: the box's f_P ends near 0.5.
fp_x, fp_y = int(600 * (0.55 + 0.9) / 2), int(640 * 0.33)
events = [key("1", 49), key("2", 50), key("b", 98), key("a", 97), key("h", 104), key("y", 121),
          "MouseMoveEvent %d %d 0 0 0 0" % (fp_x, fp_y), "LeftButtonPressEvent %d %d 0 0 0 0" % (fp_x, fp_y),
          "LeftButtonReleaseEvent %d %d 0 0 0 0" % (fp_x, fp_y),
          key("Tab", 9), key("x", 120), key("w", 119)]
prefix2, doc2 = run("keys", events)
effects = doc2.get("effects", {})
kids = effects.get("children", [])
check(effects.get("blend") == "min", "b: the blend is min (%r)" % effects.get("blend"))
check(len(kids) == 1 and kids[0].get("type") == "box" and kids[0].get("attribute") == "Saturation",
      "Tab and x deleted the sphere; a made the box drive Saturation (%r)" % kids)
check(doc2.get("strokes", {}).get("hidden") == "faint", "h: hidden lines faint (%r)" % doc2.get("strokes"))
fp = kids[0].get("fP", []) if kids else []
check(len(fp) == 2 and fp[0][:2] == [0, 0] and abs(fp[1][1] - 0.5) < 0.1,
      "the f_P(1) slider set the box's f_P at t = 1 (%r)" % fp)
check("default" in doc2.get("styles", {}), "y: a default style (%r)" % doc2.get("styles"))

# f_P's nodes: a box (2), a node added after the first (p: t = 0.5), its value set by the
# value slider to about 0.75 and keyframed (k), three frames on, set to about 0.25 and
# keyframed again; a node added and removed again (p, m) leaves the keys as they were;
# labels on (l), save.
def at_value(v):
    return int(600 * (0.55 + 0.35 * v))


def click(x, y):
    return ["MouseMoveEvent %d %d 0 0 0 0" % (x, y), "LeftButtonPressEvent %d %d 0 0 0 0" % (x, y),
            "LeftButtonReleaseEvent %d %d 0 0 0 0" % (x, y)]


events = [key("2", 50), key("n", 110), key("p", 112)] + click(at_value(0.75), fp_y) + [key("k", 107)] + \
    [key("bracketright", 93)] * 3 + click(at_value(0.25), fp_y) + \
    [key("k", 107), key("p", 112), key("m", 109), key("l", 108), key("w", 119)]
prefix4, doc4 = run("nodes", events)
kids = doc4.get("effects", {}).get("children", [])
fp = kids[0].get("fP", []) if kids else []
check(len(fp) == 3 and fp[0][:2] == [0, 0] and fp[2][:2] == [1, 1] and abs(fp[1][0] - 0.5) < 1e-9 and
      abs(fp[1][1] - 0.25) < 0.1, "p added a node at t = 0.5, the value slider set it (%r)" % fp)
tracks = {t["target"]: t["keys"] for t in doc4.get("animation", {}).get("tracks", [])}
middle_keys = tracks.get("effects.box1.fP[1]", [])
check(sorted(k for k in tracks if ".fP[" in k) == ["effects.box1.fP[%d]" % i for i in range(3)],
      "k keyed each node of f_P, and p then m left those keys (%r)" % sorted(tracks))
check(len(middle_keys) == 2 and abs(middle_keys[0]["value"][1] - 0.75) < 0.1 and
      abs(middle_keys[1]["value"][1] - 0.25) < 0.1 and middle_keys[0]["value"][0] == 0.5,
      "the middle node's keys hold its values at frames 0 and 3 (%r)" % middle_keys)
check(doc4.get("labels", {}).get("all") is True and "labels" not in doc2,
      "l: labels on (every object), kept in the document (%r)" % doc4.get("labels"))
svg4 = open(prefix4 + ".svg").read() if os.path.exists(prefix4 + ".svg") else ""
check('inkscape:label="labels"' in svg4, "the saved drawing has its label layer")
redraw4 = os.path.join(out, "redraw_nodes.svg")
p = subprocess.run([illustrate, "render", mesh, "--effects", prefix4 + ".json", "-o", redraw4, "-q"],
                   capture_output=True, text=True)
check(p.returncode == 0 and svg4 and open(redraw4).read() == svg4,
      "illustrate draws the saved document's frame, labels and f_P included, byte for byte (%s)" % p.stderr)

# A camera effect (5): its line widget and frustum in the left view, keyed (k) where it
# stands; illustrate draws the saved document as the animator did.
prefix5, doc5 = run("camera", [key("5", 53), key("k", 107), key("w", 119)],
                    "--screenshot", os.path.join(out, "animator_camera.png"))
kids = doc5.get("effects", {}).get("children", [])
tracks = {t["target"] for t in doc5.get("animation", {}).get("tracks", [])}
check(len(kids) == 1 and kids[0].get("type") == "camera" and
      {"effects.camera1.position", "effects.camera1.focal_point"} <= tracks,
      "5: a camera effect, keyed where its camera stands and looks (%r, %r)" % (kids, sorted(tracks)))
redraw5 = os.path.join(out, "redraw_camera.svg")
p = subprocess.run([illustrate, "render", mesh, "--effects", prefix5 + ".json", "-o", redraw5, "-q"],
                   capture_output=True, text=True)
check(p.returncode == 0 and os.path.exists(prefix5 + ".svg") and
      open(redraw5, "rb").read() == open(prefix5 + ".svg", "rb").read(),
      "illustrate draws the camera effect's document as the animator did (%s)" % p.stderr)

# A saved document loads back: saved again at once, the same effects and keys.
prefix3, doc3 = run("reload", [key("w", 119)], "--scene", prefix + ".json")
check(doc3.get("effects") == doc.get("effects") and doc3.get("animation") == doc.get("animation"),
      "a saved document loads back into the animator unchanged")

if failures:
    print("TestEffectAnimator: %d failure(s)" % len(failures))
    sys.exit(1)
print("TestEffectAnimator: ok")
