"""The `illustrate` program: a real run with all outputs, and bad input that must give a
one-line error naming the file, a non-zero exit, and no output file."""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ILLUSTRATE = sys.argv[1]
DATA = sys.argv[2]
EXAMPLE = sys.argv[3]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("CHECK failed:", what, file=sys.stderr)


def run(*args):
    p = subprocess.run([ILLUSTRATE, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def expect_error(what, args, name, code=1, out=None):
    rc, stdout, stderr = run(*args)
    lines = [l for l in stderr.splitlines() if l.strip()]
    check(rc == code, "%s: exit %d (got %d: %s)" % (what, code, rc, stderr.strip()))
    check(len(lines) >= 1 and lines[0].startswith("illustrate: error: "),
          "%s: error line (got %r)" % (what, stderr))
    if code == 1:
        check(len(lines) == 1, "%s: exactly one line (got %r)" % (what, stderr))
    check(name in stderr, "%s: names %s (got %r)" % (what, name, stderr))
    if out:
        check(not os.path.exists(out), "%s: no output file" % what)
        folder = os.path.dirname(out) or "."
        leftovers = [f for f in os.listdir(folder) if ".part" in f]
        check(not leftovers, "%s: no temporary files (%s)" % (what, leftovers))


with tempfile.TemporaryDirectory() as tmp:
    svg = os.path.join(tmp, "foot.svg")
    lines_vtp = os.path.join(tmp, "foot.vtp")
    stats_json = os.path.join(tmp, "foot.json")
    rc, stdout, stderr = run("render", EXAMPLE, "-o", svg, "--hidden", "dashed", "--size",
                             "800x600", "--lines", lines_vtp, "--stats", stats_json, "--quiet")
    check(rc == 0, "render succeeds (%s)" % stderr)
    check(stdout.strip() == svg, "prints the output path")
    check(os.path.exists(svg) and open(svg).read().rstrip().endswith("</svg>"), "complete SVG")
    stats = json.load(open(stats_json))
    for key in ("triangles", "paths", "visible_length", "hidden_length", "time"):
        check(key in stats, "stats has " + key)
    check(stats["triangles"] == 4204, "4204 triangles")
    for stage in ("read", "extract", "chain", "visibility", "write"):
        check(stage in stats["time"], "time of " + stage)
    check(stats["visible_length"] > 0 and stats["hidden_length"] > 0, "visible and hidden lines")
    svg_text = open(svg).read()
    check(svg_text.count("stroke-dasharray") == stats["hidden_pieces"], "dashed hidden pieces")
    check(svg_text.count("<path") == stats["pieces"], "one path per piece")

    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(lines_vtp)
    reader.Update()
    pd = reader.GetOutput()
    check(pd.GetNumberOfLines() == stats["pieces"], "lines.vtp has every piece")
    for name in ("Visible", "EdgeType", "ObjectId", "PathId", "PathParameter"):
        check(pd.GetPointData().GetArray(name) is not None, "lines.vtp point array " + name)
    check(pd.GetFieldData().GetArray("CameraPosition") is not None, "camera in field data")

    # The lines alone, without a drawing: the same lines file, nothing else written.
    alone = os.path.join(tmp, "alone")
    os.mkdir(alone)
    alone_vtp = os.path.join(alone, "foot.vtp")
    rc, stdout, stderr = run("render", EXAMPLE, "--hidden", "dashed", "--size", "800x600",
                             "--lines", alone_vtp, "--quiet")
    check(rc == 0, "--lines without -o succeeds (%s)" % stderr)
    check(stdout.strip() == alone_vtp, "prints the lines file")
    check(os.listdir(alone) == ["foot.vtp"], "only the lines file (%s)" % os.listdir(alone))
    check(open(alone_vtp, "rb").read() == open(lines_vtp, "rb").read(),
          "the same lines as with a drawing")
    expect_error("neither -o nor data", ["render", EXAMPLE], "-o FILE", code=2)
    expect_error("animate needs -o", ["animate", EXAMPLE, os.path.join(os.path.dirname(
                 os.path.abspath(EXAMPLE)), "..", "Animation", "foot_reveal.json"), "--lines",
                 os.path.join(alone, "f_%d.vtp")], "-o FILE", code=2)

    # A reader's warning is passed on, once, in one line, and the drawing is still made.
    newer = os.path.join(tmp, "newer.vtp")
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    ball = vtkSphereSource()
    ball.Update()
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(ball.GetOutput())
    writer.SetDataModeToAscii()
    writer.SetFileName(newer)
    writer.Write()
    text = open(newer).read()
    open(newer, "w").write(text.replace('type="PolyData" version="', 'type="PolyData" version="9.9" old="', 1))
    newer_svg = os.path.join(tmp, "newer.svg")
    rc, _, stderr = run("render", newer, "-o", newer_svg, "--quiet")
    warnings = [l for l in stderr.splitlines() if l.startswith("illustrate: warning: ")]
    check(rc == 0 and os.path.exists(newer_svg), "a warning does not stop the drawing (%s)" % stderr)
    check(len(warnings) == 1 and newer in warnings[0] and "(0x" not in warnings[0],
          "one readable warning naming the file (got %r)" % stderr)


    # A unit ball far from the origin: in single precision its points are rounded to a coarse
    # grid (a warning, with the grid's step); in double precision it draws as at the origin.
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    lengths = {}
    for offset, precision, ext in ((0, 1, "vtp"), (1e6, 0, "ply"), (1e9, 1, "vtp"), (1e8, 0, "ply")):
        move = vtkTransform()
        move.Translate(offset, -offset, offset)
        moved = vtkTransformFilter()
        moved.SetTransform(move)
        moved.SetOutputPointsPrecision(precision)  # 0: single, 1: double
        moved.SetInputConnection(ball.GetOutputPort())
        far = os.path.join(tmp, "far%g.%s" % (offset, ext))
        w = vtkPLYWriter() if ext == "ply" else vtkXMLPolyDataWriter()
        w.SetInputConnection(moved.GetOutputPort())
        w.SetFileName(far)
        w.Write()
        far_stats = os.path.join(tmp, "far%g.json" % offset)
        rc, _, stderr = run("render", far, "-o", os.path.join(tmp, "far%g.svg" % offset),
                            "--stats", far_stats, "--quiet")
        rounded = [l for l in stderr.splitlines() if "single precision" in l]
        if offset == 1e8:
            check(rc == 1 and rounded and "steps of 8" in rounded[0] and "degenerate" in stderr,
                  "every face collapses at 1e8 in single precision: the warning says why (%r)" % stderr)
            continue
        check(rc == 0, "a ball at %g draws (%s)" % (offset, stderr))
        check(bool(rounded) == (precision == 0),
              "single-precision rounding at %g is reported, and only then (%r)" % (offset, stderr))
        if precision == 0:
            check("steps of 0.0625" in rounded[0] and "far1e+06" in rounded[0], rounded[0])
        lengths[offset] = json.load(open(far_stats))["visible_length"]
    check(abs(lengths[1e9] - lengths[0]) < 1e-6 * lengths[0],
          "a double-precision ball at 1e9 draws as at the origin (%r)" % lengths)
    # Two balls, one behind the other, at 1e9 in double precision: the hidden lines are those
    # at the origin (rays are traced in the scene's own frame).
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    behind = vtkTransform()
    behind.Translate(0.6, 0.2, -1.5)
    second = vtkTransformFilter()
    second.SetTransform(behind)
    second.SetInputConnection(ball.GetOutputPort())
    pair = vtkAppendPolyData()
    pair.AddInputConnection(ball.GetOutputPort())
    pair.AddInputConnection(second.GetOutputPort())
    hidden = {}
    for offset in (0, 1e9):
        move = vtkTransform()
        move.Translate(offset, offset, -offset)
        moved = vtkTransformFilter()
        moved.SetTransform(move)
        moved.SetOutputPointsPrecision(1)
        moved.SetInputConnection(pair.GetOutputPort())
        far = os.path.join(tmp, "pair%g.vtp" % offset)
        w = vtkXMLPolyDataWriter()
        w.SetInputConnection(moved.GetOutputPort())
        w.SetFileName(far)
        w.Write()
        far_stats = os.path.join(tmp, "pair%g.json" % offset)
        rc, _, stderr = run("render", far, "-o", os.path.join(tmp, "pair%g.svg" % offset),
                            "--view", "front", "--stats", far_stats, "--quiet")
        check(rc == 0, "two balls at %g draw (%s)" % (offset, stderr))
        st = json.load(open(far_stats)) if rc == 0 else {}
        hidden[offset] = (st.get("hidden_length", -1), st.get("pieces", -1))
    check(hidden[0][0] > 0 and hidden[0][1] == hidden[1e9][1] and
          abs(hidden[1e9][0] - hidden[0][0]) < 1e-6 * hidden[0][0],
          "two balls at 1e9 hide each other as at the origin (%r)" % hidden)
    # Text meshes with a UTF-8 byte-order mark or classic-Mac CR line endings read like the
    # same files without (a binary PLY whose header lines end in CR too); a broken one still
    # names its own file and line.
    tet = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    tris = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    obj_text = "".join("v %g %g %g\n" % p for p in tet) + "".join(
        "f %d %d %d\n" % tuple(i + 1 for i in t) for t in tris)
    ply_head = ("ply\nformat %s 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                "end_header\n")
    ply_ascii = ply_head % "ascii" + "".join("%g %g %g\n" % p for p in tet) + "".join(
        "3 %d %d %d\n" % t for t in tris)
    import struct
    ply_bin = (ply_head % "binary_little_endian").encode() + b"".join(
        struct.pack("<3f", *p) for p in tet) + b"".join(struct.pack("<B3i", 3, *t) for t in tris)
    stl_text = "solid t\n" + "".join("facet normal 0 0 0\nouter loop\n" + "".join(
        "vertex %g %g %g\n" % tet[i] for i in t) + "endloop\nendfacet\n" for t in tris) + "endsolid t\n"
    copies = os.path.join(tmp, "copies")  # the temporary folder of these runs
    os.mkdir(copies)
    saved_tmpdir = os.environ.get("TMPDIR")
    os.environ["TMPDIR"] = copies
    variants = {}
    for ext, text in (("obj", obj_text.encode()), ("ply", ply_ascii.encode()), ("stl", stl_text.encode())):
        variants["bom." + ext] = b"\xef\xbb\xbf" + text
        variants["cr." + ext] = text.replace(b"\n", b"\r")
        variants["bomcr." + ext] = b"\xef\xbb\xbf" + text.replace(b"\n", b"\r")
    # ASCII STL as VTK's reader takes it: keywords in any case, blanks first, a UTF-8 name.
    variants["upper.stl"] = stl_text.upper().encode()
    variants["indented.stl"] = ("  \n\t" + stl_text.replace("solid t", "solid Gehäuse 1")).encode()
    # (a name of many UTF-8 bytes, which VTK's reader would take for binary: read via a copy)
    variants["wide_name.stl"] = stl_text.upper().replace("SOLID T", "SOLID 零件模型测试").encode()
    head_end = ply_bin.index(b"end_header\n") + 11
    variants["crbin.ply"] = ply_bin[:head_end].replace(b"\n", b"\r") + ply_bin[head_end:]
    variants["bombin.ply"] = b"\xef\xbb\xbf" + ply_bin
    for name, data in sorted(variants.items()):
        mesh = os.path.join(tmp, name)
        open(mesh, "wb").write(data)
        st_file = os.path.join(tmp, name + ".json")
        rc, _, stderr = run("render", mesh, "-o", os.path.join(tmp, name + ".svg"), "--stats",
                            st_file, "--quiet")
        check(rc == 0 and json.load(open(st_file))["triangles"] == 4,
              "%s reads as 4 triangles (%s)" % (name, stderr))
    broken = os.path.join(tmp, "broken_cr.obj")
    open(broken, "wb").write(b"\xef\xbb\xbf" + obj_text.replace("f 1 2 4", "f 1 2 9").encode().replace(b"\n", b"\r"))
    expect_error("a CR-only OBJ with a bad index", ["render", broken, "-o", os.path.join(tmp, "b.svg")],
                 broken + ": line 6: face index '9'")
    # OBJ corners are checked as VTK's reader will read them: texture coordinates and
    # normals that do not exist crashed it (a byte-order mark makes a temporary copy too);
    # blanks before a command and a backslash continuing a line are read as VTK reads them.
    vt_vn = "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
    good_objs = {
        "indented": "".join("  v %g %g %g\n" % p for p in tet) + obj_text.split("\n", 4)[4],
        "continued": obj_text.replace("f 1 3 2\n", "f 1 3 \\\n  2\n"),
        "negative_vt_vn": "".join("v %g %g %g\n" % p for p in tet) + vt_vn + "".join(
            "f %d/-3/-1 %d/-2/-1 %d/-1/-1\n" % tuple(i + 1 for i in t) for t in tris),
    }
    good_objs["vt_vn"] = "".join("v %g %g %g\n" % p for p in tet) + vt_vn + "".join(
        "f %d/1/1 %d/2/1 %d/3/1\n" % tuple(i + 1 for i in t) for t in tris)
    for name, text in sorted(good_objs.items()):
        mesh = os.path.join(tmp, "good_%s.obj" % name)
        open(mesh, "wb").write(b"\xef\xbb\xbf" + text.encode())
        st_file = mesh + ".json"
        rc, _, stderr = run("render", mesh, "-o", mesh + ".svg", "--stats", st_file, "--quiet")
        check(rc == 0 and json.load(open(st_file))["triangles"] == 4,
              "OBJ %s reads as 4 triangles (%s)" % (name, stderr))
    bad_objs = {
        "vt_past_end": (vt_vn + obj_text.replace("f 1 3 2", "f 1/1 3/2 2/4"), "texture coordinate index '4'"),
        "vt_zero": (vt_vn + obj_text.replace("f 1 3 2", "f 1/0 3/2 2/3"), "texture coordinate index '0'"),
        "vn_missing": (obj_text.replace("f 1 3 2", "f 1//1 3//1 2//1"), "normal index '1'"),
        "vn_negative": (vt_vn + obj_text.replace("f 1 3 2", "f 1//-2 3//-2 2//-2"), "normal index '-2'"),
        "empty_vt": (vt_vn + obj_text.replace("f 1 3 2", "f 1/ 3/ 2/"), "'1/' is not a corner"),
        "comment_after": (obj_text.replace("f 1 3 2", "f 1 3 2 # one"), "a comment after the corners"),
        "hex_vertex": (obj_text.replace("v 1 0 0", "v 0x1p0 0 0"), "not a finite number ('0x1p0')"),
    }
    for name, (text, message) in sorted(bad_objs.items()):
        mesh = os.path.join(tmp, "bad_%s.obj" % name)
        open(mesh, "wb").write(b"\xef\xbb\xbf" + text.encode())
        expect_error("OBJ " + name, ["render", mesh, "-o", os.path.join(tmp, "b.svg")], message)
    check(not os.listdir(copies), "no temporary text copies left (%r)" % os.listdir(copies))
    if saved_tmpdir is None:
        del os.environ["TMPDIR"]
    else:
        os.environ["TMPDIR"] = saved_tmpdir

    # --min-path-length leaves out the short paths (counted in the stats), nothing else.
    counts = {}
    for m in ("0", "8"):
        out_svg, out_stats = os.path.join(tmp, "mp%s.svg" % m), os.path.join(tmp, "mp%s.json" % m)
        rc, _, stderr = run("render", EXAMPLE, "--split-parts", "--min-path-length", m, "-o", out_svg,
                            "--stats", out_stats, "--quiet")
        check(rc == 0, "--min-path-length %s draws (%s)" % (m, stderr))
        st = json.load(open(out_stats))
        counts[m] = (st["paths"], st["dropped_paths"], open(out_svg).read().count("<path"))
    check(counts["0"][1] == 0 and counts["8"][1] > 0 and counts["8"][0] == counts["0"][0] and
          counts["0"][2] - counts["8"][2] <= counts["8"][1] and counts["8"][2] < counts["0"][2],
          "short paths dropped and counted (%r)" % counts)

    # Context objects: the foot bones inside an enclosing "skin" (an ellipsoid around them)
    # made a context object have exactly the visible lines they have without it, seen by the
    # same camera; without --context the skin hides almost all of them. A scene document's
    # objects.skin.occludes false does the same; a pattern that matches nothing is an error.
    from vtkmodules.vtkIOPLY import vtkPLYReader
    foot_reader = vtkPLYReader()
    foot_reader.SetFileName(EXAMPLE)
    foot_reader.Update()
    fb = foot_reader.GetOutput().GetBounds()
    shell = vtkSphereSource()
    shell.SetThetaResolution(64)
    shell.SetPhiResolution(32)
    fit = vtkTransform()
    fit.Translate((fb[0] + fb[1]) / 2, (fb[2] + fb[3]) / 2, (fb[4] + fb[5]) / 2)
    fit.Scale(1.3 * (fb[1] - fb[0]), 1.3 * (fb[3] - fb[2]), 1.3 * (fb[5] - fb[4]))
    fitted = vtkTransformFilter()
    fitted.SetTransform(fit)
    fitted.SetInputConnection(shell.GetOutputPort())
    skin = os.path.join(tmp, "skin.vtp")
    w = vtkXMLPolyDataWriter()
    w.SetInputConnection(fitted.GetOutputPort())
    w.SetFileName(skin)
    w.Write()

    def lengths_by_object(vtp):
        rd = vtkXMLPolyDataReader()
        rd.SetFileName(vtp)
        rd.Update()
        pd = rd.GetOutput()
        vis, obj = pd.GetCellData().GetArray("Visible"), pd.GetCellData().GetArray("ObjectId")
        names = pd.GetFieldData().GetAbstractArray("ObjectNames")
        out = {}
        for c in range(pd.GetNumberOfCells()):
            ids = pd.GetCell(c).GetPointIds()
            length = sum(math.dist(pd.GetPoint(ids.GetId(k)), pd.GetPoint(ids.GetId(k + 1)))
                         for k in range(ids.GetNumberOfIds() - 1))
            key = (names.GetValue(int(obj.GetValue(c))), int(vis.GetValue(c)))
            out[key] = out.get(key, 0) + length
        return out

    foot_cam = os.path.join(tmp, "foot_cam.json")
    rd = vtkXMLPolyDataReader()
    rd.SetFileName(lines_vtp)  # the first run's lines: their camera
    rd.Update()
    fdata = rd.GetOutput().GetFieldData()
    comp = lambda n: [fdata.GetArray(n).GetComponent(0, k) for k in range(fdata.GetArray(n).GetNumberOfComponents())]
    json.dump({"position": comp("CameraPosition"), "focal_point": comp("CameraFocalPoint"),
               "view_up": comp("CameraViewUp"), "view_angle": comp("CameraViewAngle")[0]},
              open(foot_cam, "w"))
    context_doc = os.path.join(tmp, "context.json")
    json.dump({"version": 1, "objects": {"skin": {"occludes": False}}}, open(context_doc, "w"))
    runs = {"alone": [EXAMPLE], "context": [EXAMPLE, skin, "--context", "sk*"],
            "document": [EXAMPLE, skin, "--effects", context_doc], "occluding": [EXAMPLE, skin]}
    found = {}
    for what, args in runs.items():
        vtp = os.path.join(tmp, "ctx_%s.vtp" % what)
        rc, _, stderr = run("render", *args, "-o", os.path.join(tmp, "ctx_%s.svg" % what), "--lines", vtp,
                            "--camera", foot_cam, "--hidden", "dashed", "--quiet")
        check(rc == 0, "context run %s (%s)" % (what, stderr))
        found[what] = lengths_by_object(vtp) if rc == 0 else {}
    # Visible is 1 (nothing in front), 2 (seen through the context skin) or 0 (hidden).
    bones = lambda d: (d.get(("foot_bones_26", 1), 0) + d.get(("foot_bones_26", 2), 0),
                       d.get(("foot_bones_26", 0), 0))
    same = lambda a, b: all(abs(x - y) <= 1e-9 * max(1.0, abs(y)) for x, y in zip(a, b))
    check(bones(found["alone"])[0] > 0 and same(bones(found["context"]), bones(found["alone"])) and
          same(bones(found["document"]), bones(found["alone"])),
          "a context object changes none of the bones' lines (%r)" % found)
    # Lines are classified by what is in front: the bones' lines inside the skin are seen
    # through it, those of the toes' ends that poke out of it are plainly visible, as
    # visible as when the skin occludes.
    through = found["context"].get(("foot_bones_26", 2), 0)
    plain, outside = found["context"].get(("foot_bones_26", 1), 0), found["occluding"].get(("foot_bones_26", 1), 0)
    check(through > 0.9 * bones(found["alone"])[0] and found["alone"].get(("foot_bones_26", 2), 0) == 0,
          "the bones' lines inside the skin are seen through it (%r)" % found["context"])
    check(plain > 0 and abs(plain - outside) <= 1e-3 * outside,
          "the lines outside the skin are plainly visible (%g, %g when it occludes)" % (plain, outside))
    # Their own sub-layer in SVG, and their own look: --through-context (or the scene
    # document's strokes.through_context_opacity) makes them lighter, nothing else.
    through_doc = os.path.join(tmp, "through.json")
    json.dump({"version": 1, "objects": {"skin": {"occludes": False}},
               "strokes": {"through_context_opacity": 0.5}}, open(through_doc, "w"))
    for what, extra in {"option": ["--context", "sk*", "--through-context", "0.5"],
                        "document": ["--effects", through_doc]}.items():
        out_svg = os.path.join(tmp, "through_%s.svg" % what)
        rc, _, stderr = run("render", EXAMPLE, skin, *extra, "-o", out_svg, "--camera", foot_cam,
                            "--quiet")
        check(rc == 0, "--through-context %s (%s)" % (what, stderr))
        text = open(out_svg).read() if rc == 0 else ""
        layer = text.find('id="object-0-through-context"')
        end = text.find("</g>", layer)
        inside = text[layer:end]
        rest = text[:layer] + text[end:]
        check(layer >= 0 and 'inkscape:label="foot_bones_26 through context"' in text,
              "%s: a through-context sub-layer" % what)
        check(inside.count("<path") > 0 and inside.count("<path") == inside.count('stroke-opacity="0.5"'),
              "%s: its lines at half opacity" % what)
        check(rest.count('stroke-opacity="0.5"') == 0, "%s: no other line is lighter" % what)
    check(found["context"].get(("skin", 1), 0) > 0, "the context object is drawn (%r)" % found["context"])
    check(bones(found["occluding"])[0] < 0.1 * bones(found["alone"])[0],
          "an occluding skin hides the bones (%r)" % found["occluding"])
    expect_error("--context matching nothing", ["render", EXAMPLE, "--context", "nosuch*", "-o",
                 os.path.join(tmp, "nc.svg")], "nosuch*", code=2)

    # --only and --exclude: the lines of the objects left are the only ones; the others draw
    # nothing; a scene document's "visible": false leaves an object out too.
    hide_doc = os.path.join(tmp, "hide.json")
    json.dump({"version": 1, "objects": {"foot_bones_26/part 3": {"visible": False}}}, open(hide_doc, "w"))
    picks = {"only": ["--only", "*/part 3"], "exclude": ["--exclude", "*/part 3"],
             "document": ["--effects", hide_doc]}
    for what, extra in picks.items():
        vtp = os.path.join(tmp, "pick_%s.vtp" % what)
        rc, _, stderr = run("render", EXAMPLE, "--split-parts", *extra, "-o",
                            os.path.join(tmp, "pick_%s.svg" % what), "--lines", vtp, "--quiet")
        check(rc == 0, "%s draws (%s)" % (what, stderr))
        names = set(k[0] for k in lengths_by_object(vtp)) if rc == 0 else set()
        if what == "only":
            check(names == {"foot_bones_26/part 3"}, "--only keeps one object's lines (%r)" % names)
        else:
            check(len(names) > 10 and "foot_bones_26/part 3" not in names,
                  "%s leaves one object out (%r)" % (what, sorted(names)[:5]))
    # --min-part-triangles: small parts go, the others keep their names (part numbers).
    vtp = os.path.join(tmp, "bigparts.vtp")
    big_stats = os.path.join(tmp, "bigparts.json")
    rc, _, stderr = run("render", EXAMPLE, "--split-parts", "--min-part-triangles", "200", "-o",
                        os.path.join(tmp, "bigparts.svg"), "--lines", vtp, "--stats", big_stats, "--quiet")
    all_names = set(k[0] for k in lengths_by_object(os.path.join(tmp, "pick_exclude.vtp"))) | {"foot_bones_26/part 3"}
    big_names = set(k[0] for k in lengths_by_object(vtp)) if rc == 0 else set()
    st = json.load(open(big_stats)) if rc == 0 else {}
    check(rc == 0 and 0 < len(big_names) < len(all_names) and big_names <= all_names and
          st.get("dropped_parts", 0) + st.get("objects", 0) == 26,
          "--min-part-triangles drops small parts, keeping the others' names (%r, %r)" % (sorted(big_names), st.get("dropped_parts")))
    expect_error("--exclude everything", ["render", EXAMPLE, "--exclude", "*", "-o",
                 os.path.join(tmp, "none.svg")], "no object", code=2)

    # Anatomical views of the brain atlas (RAS, Z superior): from the front the left eye
    # (on the patient's left, +x) lies right of the right eye; turned by --azimuth 180 it
    # is the posterior view, mirrored.
    atlas = os.path.join(DATA, "anatomy", "spl_brain_deep_structures_and_orbits.glb")
    if os.path.exists(atlas):
        def eye_x(args):
            vtp = os.path.join(tmp, "anat.vtp")
            rc, _, stderr = run("render", atlas, *args, "-o", os.path.join(tmp, "anat.svg"),
                                "--strokes", vtp, "--quiet")
            check(rc == 0, "anatomical view %r (%s)" % (args, stderr))
            rd = vtkXMLPolyDataReader()
            rd.SetFileName(vtp)
            rd.Update()
            pd = rd.GetOutput()
            names = pd.GetFieldData().GetAbstractArray("ObjectNames")
            obj = pd.GetPointData().GetArray("ObjectId")
            xs = {}
            for i in range(pd.GetNumberOfPoints()):
                n = names.GetValue(int(obj.GetValue(i)))
                for side in ("left_eyeball", "right_eyeball"):
                    if n.endswith(side):
                        xs.setdefault(side, []).append(pd.GetPoint(i)[0])
            return {k: sum(v) / len(v) for k, v in xs.items()}
        front = eye_x(["--orientation", "RAS", "--view", "anterior"])
        back = eye_x(["--orientation", "RAS", "--view", "anterior", "--azimuth", "180"])
        check(front.get("left_eyeball", 0) > front.get("right_eyeball", 1e9) and
              back.get("left_eyeball", 1e9) < back.get("right_eyeball", 0),
              "anterior view: the patient's left on the image's right, mirrored behind (%r %r)"
              % (front, back))

    # --background and --transparent reach the image; --randomness moves a style's strokes
    # (the same for the same frame); --up turns a named view.
    from vtkmodules.vtkIOImage import vtkPNGReader
    def corner(args):
        png = os.path.join(tmp, "corner.png")
        rc, _, stderr = run("render", EXAMPLE, *args, "-o", png, "--size", "64x48", "--quiet")
        check(rc == 0, "render %r (%s)" % (args, stderr))
        rd = vtkPNGReader()
        rd.SetFileName(png)
        rd.Update()
        img = rd.GetOutput()
        return [img.GetScalarComponentAsDouble(0, 0, 0, k) for k in range(img.GetNumberOfScalarComponents())]
    check(corner(["--background", "0.2,0.4,0.6"])[:3] == [51, 102, 153], "--background colours the image")
    check(corner(["--transparent"])[-1] == 0, "--transparent leaves the background clear")
    svgs = []
    for r in ("0", "3", "3"):
        out_svg = os.path.join(tmp, "rnd.svg")
        rc, _, stderr = run("render", EXAMPLE, "--style", "sketchy", "--randomness", r, "-o", out_svg, "--quiet")
        svgs.append(open(out_svg).read() if rc == 0 else "")
    check(svgs[0] != svgs[1] and svgs[1] == svgs[2] and svgs[1], "--randomness: other strokes, reproducible")
    def aspect(args):
        vtp = os.path.join(tmp, "up.vtp")
        rc, _, stderr = run("render", EXAMPLE, "--view", "front", *args, "-o", os.path.join(tmp, "up.svg"),
                            "--strokes", vtp, "--quiet")
        rd = vtkXMLPolyDataReader()
        rd.SetFileName(vtp)
        rd.Update()
        b = rd.GetOutput().GetBounds()
        return (b[1] - b[0]) / (b[3] - b[2])
    wide, turned = aspect([]), aspect(["--up", "1,0,0"])
    check(wide > 1.2 and turned < 1 / 1.2, "--up 1,0,0 turns the front view a quarter (%g, %g)" % (wide, turned))

    # --color and --width per object (pattern=value), over the document's.
    vtp = os.path.join(tmp, "colors.vtp")
    rc, _, stderr = run("render", EXAMPLE, "--split-parts", "--color", "*/part 3=0.8,0,0.2",
                        "--width", "*/part 4=3", "-o", os.path.join(tmp, "colors.svg"), "--strokes", vtp,
                        "--quiet")
    check(rc == 0, "--color and --width draw (%s)" % stderr)
    rd = vtkXMLPolyDataReader()
    rd.SetFileName(vtp)
    rd.Update()
    pd = rd.GetOutput()
    names = pd.GetFieldData().GetAbstractArray("ObjectNames")
    obj, col, wid = (pd.GetPointData().GetArray(a) for a in ("ObjectId", "Color", "Width"))
    seen = {}
    for i in range(pd.GetNumberOfPoints()):
        n = names.GetValue(int(obj.GetValue(i)))
        seen.setdefault(n, set()).add((tuple(round(col.GetComponent(i, k), 3) for k in range(3)),
                                      round(wid.GetValue(i), 3)))
    check(seen.get("foot_bones_26/part 3") == {((0.8, 0.0, 0.2), 1.5)} and
          seen.get("foot_bones_26/part 4") == {((0.0, 0.0, 0.0), 4.5)} and
          seen.get("foot_bones_26/part 5") == {((0.0, 0.0, 0.0), 1.5)},
          "per-object colour and width from the command line (%r)" % {k: seen.get(k) for k in
                                                                       ("foot_bones_26/part 3", "foot_bones_26/part 4")})

    # A dashed style with dashed hidden lines: a warning that they look alike.
    rc, _, stderr = run("render", EXAMPLE, "--style", "dashed", "--hidden", "dashed", "-o",
                        os.path.join(tmp, "alike.svg"), "--quiet")
    check(rc == 0 and "look alike" in stderr, "dashed style and dashed hidden lines: a warning (%r)" % stderr)
    rc, _, stderr = run("render", EXAMPLE, "--style", "dashed", "--hidden", "dashed_faint", "-o",
                        os.path.join(tmp, "alike.svg"), "--quiet")
    check(rc == 0 and "look alike" not in stderr, "dashed_faint: no warning (%r)" % stderr)

    # Settings for a group name above the scene's objects are not a misspelling.
    group_doc = os.path.join(tmp, "group.json")
    json.dump({"version": 1, "objects": {"foot_bones_26": {"parent": "foot"}, "foot": {"width": 2}},
               "styles": {"foot": "sketchy"}}, open(group_doc, "w"))
    rc, _, stderr = run("render", EXAMPLE, "--effects", group_doc, "-o", os.path.join(tmp, "g.svg"),
                        "--quiet")
    check(rc == 0, "settings for a group above an object are accepted (%s)" % stderr)

    # Animation: every frame of the scene's animation, each written whole; --frames, and
    # --resume writes only what is missing, the same bytes as an uninterrupted run.
    reveal = os.path.join(os.path.dirname(os.path.dirname(EXAMPLE)), "Animation", "foot_reveal.json")
    frames = os.path.join(tmp, "frames")
    os.mkdir(frames)
    pattern = os.path.join(frames, "f_%03d.svg")
    rc, stdout, stderr = run("animate", EXAMPLE, reveal, "-o", pattern, "--size", "320x240", "--quiet")
    check(rc == 0, "animate succeeds (%s)" % stderr)
    names = sorted(os.listdir(frames))
    check(names == ["f_%03d.svg" % k for k in range(25)], "25 frames (got %s)" % names[:5])
    first = {n: open(os.path.join(frames, n), "rb").read() for n in names}
    check(first["f_000.svg"] != first["f_012.svg"], "frames differ as the sweep moves")
    check(all(b.rstrip().endswith(b"</svg>") for b in first.values()), "every frame complete")
    for n in ("f_005.svg", "f_017.svg"):
        os.remove(os.path.join(frames, n))
    open(os.path.join(frames, "f_009.svg"), "wb").write(first["f_009.svg"][:100])  # cut short
    rc, stdout, stderr = run("animate", EXAMPLE, reveal, "-o", pattern, "--size", "320x240", "--quiet",
                             "--resume")
    check(rc == 0 and "3 frame(s) written, 22 kept" in stdout,
          "resume writes the missing and the cut-short frames (%s)" % stdout)
    check(all(open(os.path.join(frames, n), "rb").read() == first[n] for n in names),
          "a resumed render equals an uninterrupted one byte for byte")
    # The 3D lines and strokes of each frame, by frame patterns of their own.
    rc, _, stderr = run("animate", EXAMPLE, reveal, "-o", os.path.join(tmp, "lf_%d.svg"),
                        "--lines", os.path.join(tmp, "ll_%d.vtp"), "--strokes",
                        os.path.join(tmp, "ls_%d.vtp"), "--frames", "0:1", "--quiet")
    check(rc == 0 and all(os.path.exists(os.path.join(tmp, n % k)) for n in ("ll_%d.vtp", "ls_%d.vtp")
                          for k in (0, 1)), "--lines and --strokes per frame (%s)" % stderr)
    expect_error("--lines without a frame pattern", ["animate", EXAMPLE, reveal, "-o",
                 os.path.join(tmp, "lg_%d.svg"), "--lines", os.path.join(tmp, "one.vtp")], "--lines",
                 code=2, out=os.path.join(tmp, "lg_0.svg"))
    rc, stdout, _ = run("animate", EXAMPLE, reveal, "-o", os.path.join(tmp, "part_%d.svg"),
                        "--frames", "3:5", "--quiet")
    check(rc == 0 and sorted(f for f in os.listdir(tmp) if f.startswith("part_")) ==
          ["part_3.svg", "part_4.svg", "part_5.svg"], "--frames 3:5")
    # A camera orbit: contours follow the previous frame's parameterisation, so frames are
    # chained in order; --frames and --resume still give the bytes of the whole run.
    orbit_doc = os.path.join(tmp, "orbit.json")
    json.dump({"version": 1, "camera": {"position": [200, 100, 300], "focal_point": [0, 0, 0]},
               "styles": {"default": "sketchy"},
               "animation": {"fps": 10, "start": 0, "end": 1, "tracks": [
                   {"target": "camera.position", "interpolation": "linear", "keys": [
                       {"time": 0, "value": [200, 100, 300]}, {"time": 1, "value": [300, 100, 200]}]}]}},
              open(orbit_doc, "w"))
    orbit_dir = os.path.join(tmp, "orbit")
    os.mkdir(orbit_dir)
    opattern = os.path.join(orbit_dir, "o_%02d.svg")
    rc, _, stderr = run("animate", EXAMPLE, orbit_doc, "-o", opattern, "--size", "320x240", "--quiet")
    whole = {n: open(os.path.join(orbit_dir, n), "rb").read() for n in sorted(os.listdir(orbit_dir))}
    check(rc == 0 and len(whole) == 11, "orbit frames (%d, %s)" % (len(whole), stderr))
    for n in ("o_03.svg", "o_07.svg"):
        os.remove(os.path.join(orbit_dir, n))
    rc, _, _ = run("animate", EXAMPLE, orbit_doc, "-o", opattern, "--size", "320x240", "--quiet",
                   "--resume")
    check(rc == 0 and all(open(os.path.join(orbit_dir, n), "rb").read() == b for n, b in whole.items()),
          "a resumed orbit equals the whole one byte for byte")
    # Labels in an animation keep their anchors near those of the frame before.
    lab_dir = os.path.join(tmp, "orbit_labels")
    os.mkdir(lab_dir)
    rc, _, stderr = run("animate", EXAMPLE, orbit_doc, "-o", os.path.join(lab_dir, "l_%02d.svg"), "--size",
                        "640x480", "--split-parts", "--labels-for", "*part 3", "--labels-for", "*part 15",
                        "--labels-for", "*part 20", "--quiet")
    anchors = []
    for n in sorted(os.listdir(lab_dir)):
        t = open(os.path.join(lab_dir, n)).read()
        t = t[t.find('id="labels"'):]
        anchors.append(dict(zip(re.findall(r'>([^<]*)</text>', t), [tuple(map(float, m)) for m in re.findall(
            r'<path d="M[-0-9.]+ [-0-9.]+ L([-0-9.]+) ([-0-9.]+)" fill="none"', t)])))
    steps = [math.hypot(a[k][0] - b[k][0], a[k][1] - b[k][1]) for a, b in zip(anchors, anchors[1:])
             for k in a if k in b]
    check(rc == 0 and len(anchors) == 11 and len(steps) >= 20 and max(steps) < 25,
          "label anchors follow the previous frame (%s %r)" % (stderr, [round(x, 1) for x in steps][:12]))
    # Resumed, or only some frames: the labels are placed as in the whole run (the frames
    # not drawn still place theirs, which the next frame follows).
    lab_whole = {n: open(os.path.join(lab_dir, n), "rb").read() for n in sorted(os.listdir(lab_dir))}
    lab_args = ["animate", EXAMPLE, orbit_doc, "--size", "640x480", "--split-parts", "--labels", "*part 3",
                "--labels", "*part 15", "--labels=*part 20", "--quiet"]
    for n in ("l_04.svg", "l_08.svg"):
        os.remove(os.path.join(lab_dir, n))
    rc, _, stderr = run(*lab_args, "-o", os.path.join(lab_dir, "l_%02d.svg"), "--resume")
    check(rc == 0 and all(open(os.path.join(lab_dir, n), "rb").read() == b for n, b in lab_whole.items()),
          "a resumed labelled orbit equals the whole one byte for byte (%s)" % stderr)
    rc, _, stderr = run(*lab_args, "-o", os.path.join(tmp, "lp_%02d.svg"), "--frames", "6:7")
    check(rc == 0 and all(open(os.path.join(tmp, "lp_%02d.svg" % k), "rb").read() ==
                          lab_whole["l_%02d.svg" % k] for k in (6, 7)),
          "--frames 6:7 of a labelled orbit equals those frames of the whole run (%s)" % stderr)
    rc, _, _ = run("animate", EXAMPLE, orbit_doc, "-o", os.path.join(tmp, "op_%02d.svg"), "--size",
                   "320x240", "--frames", "5:6", "--quiet")
    check(rc == 0 and all(open(os.path.join(tmp, "op_%02d.svg" % k), "rb").read() ==
                          whole["o_%02d.svg" % k] for k in (5, 6)),
          "--frames 5:6 of an orbit equals those frames of the whole run")
    # An animated GIF: one graphic-control block per frame, looping, no frames left over.
    gif = os.path.join(tmp, "reveal.gif")
    rc, stdout, stderr = run("animate", EXAMPLE, reveal, "-o", gif, "--size", "160x120", "--quiet")
    data = open(gif, "rb").read() if os.path.exists(gif) else b""
    check(rc == 0 and data[:6] in (b"GIF89a", b"GIF87a"), "animated GIF written (%s)" % stderr)
    check(data.count(b"\x21\xf9\x04") == 25, "25 frames in the GIF (got %d)" % data.count(b"\x21\xf9\x04"))
    check(b"NETSCAPE2.0" in data, "the GIF loops")
    check(not [f for f in os.listdir(tmp) if f.startswith(".illustrate-frames")], "no frames left over")
    # Videos through ffmpeg: an MP4 (ftyp box) and a WebM (EBML header), complete files.
    for ext, magic in ((".mp4", b"ftyp"), (".webm", b"\x1a\x45\xdf\xa3")):
        video = os.path.join(tmp, "reveal" + ext)
        rc, stdout, stderr = run("animate", EXAMPLE, reveal, "-o", video, "--size", "161x121",
                                 "--quiet")
        data = open(video, "rb").read() if os.path.exists(video) else b""
        check(rc == 0 and magic in data[:64] and len(data) > 1000,
              "%s video written (%s)" % (ext, stderr))
    check(not [f for f in os.listdir(tmp) if ".frames-" in f or ".illustrate-frames" in f
               or ".part" in f], "no frames or partial files left over")
    # Without ffmpeg, or with one lacking the encoder, animate stops before drawing a frame;
    # an ffmpeg that fails is quoted in one line (a stand-in ffmpeg on PATH plays each part).
    fake = os.path.join(tmp, "fakebin")
    os.mkdir(fake)
    open(os.path.join(fake, "ffmpeg"), "w").write(
        '#!/bin/sh\nfor a in "$@"; do [ "$a" = -encoders ] && { echo " V....D libx264   H.264"; '
        'exit 0; }; done\necho "[libx264 @ 0x55] odd frame size" >&2\n'
        'echo "Conversion failed!" >&2\nexit 1\n')
    os.chmod(os.path.join(fake, "ffmpeg"), 0o755)
    for what, path, ext, needle in (("no ffmpeg", os.path.join(tmp, "nobin"), ".mp4", "not installed"),
                                    ("no VP9 encoder", fake, ".webm", "no libvpx-vp9 encoder"),
                                    ("ffmpeg fails", fake, ".mp4", "(it said: Conversion failed!)")):
        video = os.path.join(tmp, "fails" + ext)
        p = subprocess.run([ILLUSTRATE, "animate", EXAMPLE, reveal, "-o", video, "--size", "64x48"],
                           capture_output=True, text=True, timeout=120,
                           env=dict(os.environ, PATH=path))
        lines = [l for l in p.stderr.splitlines() if l.strip() and "%" not in l]
        check(p.returncode == 1 and len(lines) == 1 and needle in lines[0] and video in lines[0],
              "%s: one error line naming the file (%r)" % (what, p.stderr))
        check(not os.path.exists(video), "%s: no video" % what)
        if what != "ffmpeg fails":
            check("frame" not in p.stderr.lower(), "%s: refused before the frames (%r)" % (what, p.stderr))
    check(not [f for f in os.listdir(tmp) if ".frames-" in f or ".illustrate-frames" in f
               or ".part" in f], "no frames or partial files left after ffmpeg failed")
    expect_error("animate without a frame pattern", ["animate", EXAMPLE, reveal, "-o",
                 os.path.join(tmp, "one.svg")], "pattern", code=2)
    endless = os.path.join(tmp, "endless.json")
    json.dump({"version": 1, "animation": {"fps": 1000, "start": 0, "end": 1e9, "tracks": [
        {"target": "strokes.line_width", "keys": [{"time": 0, "value": 1}, {"time": 1, "value": 2}]}]}},
        open(endless, "w"))
    expect_error("an animation of a billion frames", ["animate", EXAMPLE, endless, "-o",
                 os.path.join(tmp, "e_%d.svg")], "1000000", out=os.path.join(tmp, "e_0.svg"))
    still = os.path.join(os.path.dirname(os.path.dirname(EXAMPLE)), "Effects", "foot_joints.json")
    expect_error("animate without an animation", ["animate", EXAMPLE, still, "-o",
                 os.path.join(tmp, "j_%d.svg")], still, out=os.path.join(tmp, "j_0.svg"))
    expect_error("bad --frames", ["animate", EXAMPLE, reveal, "-o", pattern, "--frames", "9:2"],
                 "--frames", code=2)

    # A glTF scene animates with its own animations: frame k at k/24 s; rigid motion and
    # skinning both change the drawing; a named animation, none, and bad names.
    if os.path.isdir(DATA):
        box = os.path.join(DATA, "gltf", "BoxAnimated.glb")
        rc, stdout, stderr = run("animate", box, "-o", os.path.join(tmp, "box_%03d.svg"),
                                 "--size", "200x200", "--quiet")
        frames = sorted(f for f in os.listdir(tmp) if f.startswith("box_"))
        # Frames 0 to floor(last key time x 24), the last key read from the file's JSON.
        raw = open(box, "rb").read()
        doc = json.loads(raw[20:20 + int.from_bytes(raw[12:16], "little")])
        end = max(doc["accessors"][s["input"]]["max"][0] for a in doc["animations"]
                  for s in a["samplers"])
        expected = int(end * 24 + 1e-9) + 1
        check(rc == 0 and len(frames) == expected,
              "glTF frames (%d, not %d; %s)" % (len(frames), expected, stderr))
        if len(frames) == expected:
            first = open(os.path.join(tmp, frames[0])).read()
            middle = open(os.path.join(tmp, frames[30])).read()
            check(first != middle, "the glTF animation moves the boxes")
        fox = os.path.join(DATA, "gltf", "Fox.glb")
        walk = os.path.join(tmp, "walk_%02d.svg")
        rc, _, stderr = run("animate", fox, "--animation", "Walk", "-o", walk, "--frames", "0:3",
                            "--size", "200x200", "--quiet")
        texts = [open(walk.replace("%02d", "%02d" % k)).read() for k in range(4)] if rc == 0 else []
        check(rc == 0 and len(set(texts)) == 4, "a skinned walk changes every frame (%s)" % stderr)
        rc, _, stderr = run("render", fox, "--time", "0.5", "--animation", "Run", "-o",
                            os.path.join(tmp, "run.svg"), "--quiet")
        check(rc == 0, "render a glTF scene at a time (%s)" % stderr)
        expect_error("unknown glTF animation", ["animate", fox, "--animation", "Fly", "-o",
                     os.path.join(tmp, "fly_%d.svg")], "Survey", code=2)
        expect_error("glTF animation none", ["animate", fox, "--animation", "none", "-o",
                     os.path.join(tmp, "none_%d.svg")], "Fox.glb",
                     out=os.path.join(tmp, "none_0.svg"))
        expect_error("--animation without glTF", ["render", EXAMPLE, "--animation", "Walk", "-o",
                     os.path.join(tmp, "x.svg")], "--animation", code=2)

        # Several glTF scenes and a static mesh animate together: each scene plays its own
        # animations (the longest sets the frames), the mesh stays; --animation picks by
        # name in the scenes that have it, the others keep their rest pose.
        both = os.path.join(tmp, "both_%03d.svg")
        rc, stdout, stderr = run("animate", box, fox, EXAMPLE, "-o", both, "--size", "200x200",
                                 "--frames", "0:30", "--quiet")
        made = sorted(f for f in os.listdir(tmp) if f.startswith("both_"))
        check(rc == 0 and len(made) == 31, "two glTF scenes and a mesh animate (%s)" % stderr)
        stats = os.path.join(tmp, "both.json")
        rc, _, stderr = run("render", box, fox, EXAMPLE, "-o", os.path.join(tmp, "both.svg"),
                            "--stats", stats, "--quiet")
        objects = json.load(open(stats))["objects"] if rc == 0 else 0
        check(rc == 0 and objects == 2 + 1 + 1, "objects of two scenes and a mesh (%s, %s)"
              % (objects, stderr))
        rc, _, stderr = run("animate", box, fox, "--animation", "Walk", "-o",
                            os.path.join(tmp, "walkbox_%d.svg"), "--frames", "0:2", "--quiet")
        check(rc == 0, "--animation of one scene among two (%s)" % stderr)
        expect_error("--animation in no scene", ["animate", box, fox, "--animation", "Fly", "-o",
                     os.path.join(tmp, "fly2_%d.svg")], "Survey", code=2)

        # Material colours: each box's lines in its material's base colour (linear in the
        # file, sRGB in the drawing); black without the option.
        def srgb(c):
            return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055
        colours = set()
        for m in doc["materials"]:
            f = m.get("pbrMetallicRoughness", {}).get("baseColorFactor", [1, 1, 1, 1])
            colours.add("#%02x%02x%02x" % tuple(int(round(255 * srgb(c))) for c in f[:3]))
        coloured = os.path.join(tmp, "box_colours.svg")
        rc, _, stderr = run("render", box, "--material-colors", "-o", coloured, "--quiet")
        strokes = set(re.findall(r'stroke="(#[0-9a-f]{6})"', open(coloured).read())) if rc == 0 else set()
        check(rc == 0 and strokes == colours,
              "material colours %s, not %s (%s)" % (sorted(strokes), sorted(colours), stderr))
        # A document's colour for one object wins; the other keeps its material's.
        doc_path = os.path.join(tmp, "box_colour.json")
        json.dump({"version": 1, "objects": {"BoxAnimated/outer_box": {"color": [1, 0, 0]}}},
                  open(doc_path, "w"))
        rc, _, stderr = run("render", box, "--material-colors", "--effects", doc_path, "-o",
                            coloured, "--quiet")
        mixed = set(re.findall(r'stroke="(#[0-9a-f]{6})"', open(coloured).read())) if rc == 0 else set()
        check(rc == 0 and "#ff0000" in mixed and len(mixed) == 2 and len(mixed & colours) == 1,
              "a document's object colour wins over the material's (%s, %s)" % (sorted(mixed), stderr))
        plain = os.path.join(tmp, "box_plain.svg")
        run("render", box, "-o", plain, "--quiet")
        check(set(re.findall(r'stroke="(#[0-9a-f]{6})"', open(plain).read())) == {"#000000"},
              "black lines without --material-colors")
        expect_error("--material-colors without glTF", ["render", EXAMPLE, "--material-colors",
                     "-o", os.path.join(tmp, "x.svg")], "--material-colors", code=2)

    # Every format is byte-identical across runs; documents carry SOURCE_DATE_EPOCH's date
    # (or none).
    for ext in ("pdf", "eps", "tiff"):
        outs = []
        for k, env in enumerate((None, None, "1700000000")):
            path = os.path.join(tmp, "same_%d.%s" % (k, ext))
            e = dict(os.environ)
            e.pop("SOURCE_DATE_EPOCH", None)
            if env:
                e["SOURCE_DATE_EPOCH"] = env
            subprocess.run([ILLUSTRATE, "render", EXAMPLE, "-o", path, "--quiet", "--size", "200x150"],
                           env=e, capture_output=True, timeout=120)
            outs.append(open(path, "rb").read() if os.path.exists(path) else b"")
        check(outs[0] and outs[0] == outs[1], ext + " byte-identical across runs")
        check(b"2023" in outs[2], ext + " carries SOURCE_DATE_EPOCH")

    # An output that is an input or another output is refused before anything runs; an
    # extra output that cannot be written leaves the earlier drawing untouched.
    keep = os.path.join(tmp, "keep.svg")
    rc, _, _ = run("render", EXAMPLE, "-o", keep, "--quiet", "--size", "100x100")
    before = open(keep, "rb").read()
    mesh_copy = os.path.join(tmp, "mesh_copy.ply")
    open(mesh_copy, "wb").write(open(EXAMPLE, "rb").read())
    expect_error("--lines is the mesh", ["render", mesh_copy, "-o", os.path.join(tmp, "x.svg"),
                 "--lines", mesh_copy], "mesh_copy.ply")
    check(open(mesh_copy, "rb").read() == open(EXAMPLE, "rb").read(), "the mesh is untouched")
    expect_error("--lines is --strokes", ["render", EXAMPLE, "-o", os.path.join(tmp, "x.svg"),
                 "--lines", os.path.join(tmp, "l.vtp"), "--strokes", os.path.join(tmp, "l.vtp")],
                 "l.vtp", out=os.path.join(tmp, "x.svg"))
    expect_error("-o is --stats", ["render", EXAMPLE, "-o", keep, "--stats", keep], "keep.svg")
    expect_error("--stats into a missing folder", ["render", EXAMPLE, "-o", keep, "--stats",
                 os.path.join(tmp, "no", "such", "s.json")], "s.json")
    check(open(keep, "rb").read() == before, "the earlier drawing is untouched")
    check(not [f for f in os.listdir(tmp) if ".part" in f or ".pending" in f], "no pending files")

    # A model of 1e-11 units is framed as it is (the named views' extent floor is relative
    # to the scene's position), not drawn as a dot.
    small = os.path.join(tmp, "small.obj")
    sz = 1e-11
    open(small, "w").write("v 0 0 0\nv %r 0 0\nv 0 %r 0\nv 0 0 %r\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
                           % (sz, sz, sz))
    rc, _, stderr = run("render", small, "-o", os.path.join(tmp, "small.svg"), "--quiet",
                        "--size", "400x400")
    xs = []
    if rc == 0:
        import re
        for m in re.finditer(r' d="M([0-9.]+) ([0-9.]+) L([0-9.]+) ([0-9.]+)"',
                             open(os.path.join(tmp, "small.svg")).read()):
            xs += [float(m.group(1)), float(m.group(3))]
    check(rc == 0 and xs and max(xs) - min(xs) > 200, "a 1e-11 model fills the view (%s)" % stderr)

    # A scene document that names its meshes animates (and renders) alone, relative paths
    # taken from its own folder.
    alone = os.path.join(os.path.dirname(os.path.dirname(EXAMPLE)), "Animation", "foot_reveal.json")
    rc, stdout, stderr = run("animate", alone, "-o", os.path.join(tmp, "alone_%03d.svg"), "--quiet",
                             "--frames", "0:1")
    check(rc == 0 and os.path.exists(os.path.join(tmp, "alone_001.svg")),
          "a document with meshes animates alone (%s)" % stderr)
    nomesh = os.path.join(tmp, "nomesh.json")
    open(nomesh, "w").write('{"version": 1}')
    expect_error("a document without meshes, no mesh", ["render", nomesh, "-o",
                 os.path.join(tmp, "nm.svg")], "meshes", code=2)

    # Other formats and inputs.
    for ext in ("pdf", "eps", "png", "tiff"):
        out = os.path.join(tmp, "foot." + ext)
        rc, _, stderr = run("render", EXAMPLE, "-o", out, "--quiet", "--view", "top")
        check(rc == 0 and os.path.getsize(out) > 100, "writes ." + ext + " " + stderr)
    cam = os.path.join(tmp, "cam.json")
    json.dump({"position": [300, 200, 400], "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
               "view_angle": 30, "parallel": False, "parallel_scale": 1}, open(cam, "w"))
    rc, _, stderr = run("render", EXAMPLE, "-o", os.path.join(tmp, "cam.svg"), "--camera", cam,
                        "--quiet")
    check(rc == 0, "camera file accepted " + stderr)
    if os.path.isdir(DATA):
        soup = os.path.join(DATA, "meshes", "mcad_spur_gears_soup.stl")
        glb = os.path.join(DATA, "anatomy", "spl_brain_deep_structures_and_orbits.glb")
        for mesh in (soup, glb):
            out = os.path.join(tmp, os.path.basename(mesh) + ".svg")
            rc, _, stderr = run("render", mesh, "-o", out, "--quiet")
            check(rc == 0 and os.path.getsize(out) > 1000, "renders " + mesh + " " + stderr)
        # glTF objects carry the file's own mesh names (read with tinygltf).
        text = open(os.path.join(tmp, os.path.basename(glb) + ".svg")).read()
        check('inkscape:label="spl_brain_deep_structures_and_orbits/51_right_putamen"' in text,
              "glTF mesh names as layer names")
        # Two objects from two files: one layer each.
        out = os.path.join(tmp, "two.svg")
        rc, _, _ = run("render", EXAMPLE, os.path.join(DATA, "anatomy", "femur_proximal.ply"),
                       "-o", out, "--quiet")
        text = open(out).read() if rc == 0 else ""
        check('inkscape:label="foot_bones_26"' in text and
              'inkscape:label="femur_proximal"' in text, "a layer per file")


    # Effects: a hierarchy from JSON drives Width; errors name the key path.
    effects_dir = os.path.join(os.path.dirname(EXAMPLE), "..", "Effects")
    joints = os.path.join(effects_dir, "foot_joints.json")
    fx_svg = os.path.join(tmp, "fx.svg")
    fx_vtp = os.path.join(tmp, "fx.vtp")
    rc, _, stderr = run("render", EXAMPLE, "-o", fx_svg, "--effects", joints, "--lines", fx_vtp,
                        "--quiet")
    check(rc == 0, "effects render " + stderr)
    reader.SetFileName(fx_vtp)
    reader.Update()
    width = reader.GetOutput().GetPointData().GetArray("Width")
    check(width is not None, "lines.vtp carries Width")
    if width is not None:
        lo, hi = width.GetRange()
        check(abs(lo - 0.5) < 1e-6 and hi > 2.0, "Width spans base to near max: %s" % ((lo, hi),))
    check('fill-rule="nonzero"' in open(fx_svg).read(), "variable width as filled outlines")

    def bad_effects(what, doc, needle):
        path = os.path.join(tmp, "bad_effects.json")
        if isinstance(doc, str):
            open(path, "w").write(doc)
        else:
            json.dump(doc, open(path, "w"))
        out_svg = os.path.join(tmp, "bad_fx.svg")
        expect_error(what, ["render", EXAMPLE, "-o", out_svg, "--effects", path], needle,
                     out=out_svg)
        _, _, stderr = run("render", EXAMPLE, "-o", out_svg, "--effects", path)
        check("bad_effects.json" in stderr, what + ": names the file")

    sphere = {"type": "sphere", "center": [0, 0, 0], "radius": 1.0}
    group = lambda *children: {"version": 1, "effects": {"type": "group", "blend": "max",
                                                          "children": list(children)}}
    bad_effects("negative radius", group(dict(sphere, radius=-1)), "effects.children[0].radius")
    bad_effects("unknown key", group(dict(sphere, colour=1)), "effects.children[0].colour")
    bad_effects("wrong type", group(dict(sphere, center="middle")), "effects.children[0].center")
    bad_effects("unknown effect", group({"type": "fog"}), "effects.children[0].type")
    bad_effects("unknown blend", {"effects": {"type": "group", "blend": "mean", "children": []}},
                "effects.blend")
    bad_effects("fP not increasing", group(dict(sphere, fP=[[0.5, 1], [0.2, 0]])),
                "effects.children[0].fP[1][0]")
    bad_effects("version", {"version": 2, "effects": sphere}, "version")
    bad_effects("attribute range", {"attributes": {"Saturation": {"base": 0, "max": 3}},
                                    "effects": sphere}, "attributes.Saturation")
    bad_effects("malformed", "{\"effects\": [", "malformed JSON")
    # The issue's own example: its scope names an object this scene does not have.
    bad_effects("unknown scope object", {
        "attributes": {"Width": {"base": 0.3, "max": 3.0}, "Saturation": {"base": 0.15, "max": 1.0}},
        "effects": {"type": "group", "blend": "max", "children": [
            {"type": "plane_sweep", "origin": [0, 0, 0], "direction": [0, 0, 1],
             "attribute": "Width", "fP": [[0, 0], [1, 1]]},
            {"type": "sphere", "center": [0, 0, 0], "radius": 0.1, "attribute": "Saturation",
             "fP": [[0, 1], [1, 0]], "scope": ["left_tibia"]}]}}, "left_tibia")


    # Intersection lines: none by default, curves where the teapot's parts cross with
    # --self-intersections, counted by type in the stats; only between objects with
    # --intersections.
    teapot = os.path.join(DATA, "meshes", "utah_teapot.ply") if DATA else ""
    if teapot and os.path.exists(teapot):
        counts = {}
        for what, extra in {"none": [], "between": ["--intersections"],
                            "within": ["--self-intersections"]}.items():
            st_json = os.path.join(tmp, "tea_%s.json" % what)
            rc, _, stderr = run("render", teapot, "--split-parts", *extra, "--stats", st_json,
                                "--quiet")
            check(rc == 0, "teapot %s (%s)" % (what, stderr))
            counts[what] = json.load(open(st_json))["edge_types"].get("intersection", 0) if rc == 0 else -1
        check(counts["none"] == 0 and counts["within"] > 100 and 0 <= counts["between"] < counts["within"],
              "intersection lines by option (%r)" % counts)

    # A file name near the 255-byte limit is written (its temporary names are shortened).
    for ext in ("svg", "png"):
        long_name = os.path.join(tmp, "n" * (250 - len(ext)) + "." + ext)
        rc, _, stderr = run("render", EXAMPLE, "-o", long_name, "--quiet")
        check(rc == 0 and os.path.exists(long_name), "a 250-byte file name (%s): %s" % (ext, stderr))
        if os.path.exists(long_name):
            os.remove(long_name)
    # Options that cannot act say so; --line-width sets a style's width.
    for what, extra, said in (("through-context alone", ["--through-context", "0.5"], "--through-context"),
                              ("background and transparent", ["--transparent", "--background", "1,0,0"],
                               "--background")):
        rc, _, stderr = run("render", EXAMPLE, *extra, "-o", os.path.join(tmp, "warn.png"), "--quiet")
        check(rc == 0 and "warning" in stderr and said in stderr, "%s warns (%r)" % (what, stderr))
    widths = {}
    for w in ("1", "4"):
        out_svg = os.path.join(tmp, "lw%s.svg" % w)
        rc, _, stderr = run("render", EXAMPLE, "--style", "clean", "--line-width", w, "-o", out_svg, "--quiet")
        widths[w] = re.findall(r'stroke-width="([0-9.]+)"', open(out_svg).read()) if rc == 0 else []
    check(widths["1"] and widths["4"] and float(widths["4"][0]) == 4 * float(widths["1"][0]),
          "--line-width sets the style's width (%r)" % {k: v[:2] for k, v in widths.items()})

    # Labels with leader lines on the brain atlas's deep structures: one per labelled
    # object, each anchor on a visible stroke of its object, no two leaders crossing, no
    # two labels overlapping; in a layer named "labels"; PDF and PNG too.
    atlas = os.path.join(DATA, "anatomy", "spl_brain_deep_structures_and_orbits.glb") if DATA else ""
    if atlas and os.path.exists(atlas):
        # The three spellings of a pattern: --labels PATTERN, --labels=PATTERN, --labels-for.
        pick = ["--labels", "*caudate*", "--labels=*putamen*", "--labels-for", "*hippocampus*",
                "--labels", "*amygdala*", "--labels", "*pallidus*"]
        lab_svg, lab_vtp = os.path.join(tmp, "labels.svg"), os.path.join(tmp, "labels.vtp")
        common = ["render", atlas, *pick, "--orientation", "RAS", "--view", "left", "--size", "1000x700"]
        rc, _, stderr = run(*common, "-o", lab_svg, "--strokes", lab_vtp, "--quiet")
        check(rc == 0, "labels render (%s)" % stderr)
        text = open(lab_svg).read() if rc == 0 else ""
        at = text.find('id="labels"')
        layer = text[at:text.find("</g>", at)] if at >= 0 else ""
        check(at >= 0 and 'inkscape:label="labels"' in layer, "a labels layer")
        leaders = [tuple(map(float, m)) for m in
                   re.findall(r'<path d="M([-0-9.]+) ([-0-9.]+) L([-0-9.]+) ([-0-9.]+)" fill="none"', layer)]
        texts = re.findall(r'<text x="([-0-9.]+)" y="([-0-9.]+)"[^>]*font-size="([0-9.]+)"[^>]*>([^<]*)</text>', layer)
        check(len(texts) >= 6 and len(leaders) == len(texts), "one label and leader each (%d, %d)" % (len(texts), len(leaders)))
        # Anchors on visible strokes of the labelled object (the label names it).
        reader.SetFileName(lab_vtp)
        reader.Update()
        st = reader.GetOutput()
        names = st.GetFieldData().GetAbstractArray("ObjectNames")
        label_of = lambda n: re.sub(r"^[0-9]+[_ ]", "", n.split("/")[-1]).replace("_", " ")
        vis, obj = st.GetCellData().GetArray("Visible"), st.GetCellData().GetArray("ObjectId")
        points = {}
        for c in range(st.GetNumberOfCells()):
            if vis.GetValue(c) == 0:
                continue
            ids = st.GetCell(c).GetPointIds()
            name = label_of(names.GetValue(int(obj.GetValue(c))))
            points.setdefault(name, []).extend(st.GetPoint(ids.GetId(k))[:2] for k in range(ids.GetNumberOfIds()))
        far = 0.0
        for (x0, y0, ax, ay), (tx, ty, size, label) in zip(leaders, texts):
            near = min((math.hypot(ax - p[0], ay - p[1]) for p in points.get(label, [])), default=1e9)
            far = max(far, near)
        check(far < 0.02, "every anchor lies on a visible stroke of its object (%g px off)" % far)
        def crosses(a, b):
            o = lambda p, q, r: (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
            p1, p2, p3, p4 = a[:2], a[2:], b[:2], b[2:]
            return o(p1, p2, p3) * o(p1, p2, p4) < 0 and o(p3, p4, p1) * o(p3, p4, p2) < 0
        crossing = sum(crosses(leaders[i], leaders[j]) for i in range(len(leaders)) for j in range(i))
        check(crossing == 0, "no two leaders cross (%d pairs do)" % crossing)
        # Labels on one side share a column: their rows are at least a font size apart; the
        # sides lie either side of the drawing.
        overlapping = 0
        for i in range(len(texts)):
            for j in range(i):
                same_side = (leaders[i][0] < 500) == (leaders[j][0] < 500)
                if same_side and abs(float(texts[i][1]) - float(texts[j][1])) < float(texts[i][2]):
                    overlapping += 1
        check(overlapping == 0, "no two labels overlap (%d pairs do)" % overlapping)
        # Label texts from a CSV (by the label number that starts a glTF node's name), in
        # the font asked for; a CSV that names nothing is an error.
        names_csv = os.path.join(tmp, "names.csv")
        open(names_csv, "w").write("label,name\n11,Nucleus_caudatus_sinister\n50,Nucleus_caudatus_dexter\n")
        named_svg = os.path.join(tmp, "named.svg")
        rc, _, stderr = run(*common, "--label-names", names_csv, "--label-font", "serif", "-o", named_svg,
                            "--quiet")
        named = re.findall(r'font-family="([^"]*)"[^>]*>([^<]*)</text>', open(named_svg).read()) if rc == 0 else []
        check(rc == 0 and ("serif", "Nucleus caudatus sinister") in named and
              ("serif", "left putamen") in named and all(f == "serif" for f, _ in named),
              "label texts from a CSV (%s %r)" % (stderr, named[:4]))
        open(names_csv, "w").write("label,name\n999,Nothing\n")
        expect_error("a CSV that names nothing", [*common, "--label-names", names_csv, "-o", named_svg],
                     "names none")
        # A scene document's labels: its "labels" section (side, size, font) and the
        # objects' "label" keys (a text, or true for the object's own name) label just
        # those objects; --labels then labels every object, with the document's texts;
        # command-line settings win over the document's.
        atlas_root = "spl_brain_deep_structures_and_orbits/"
        doc_json = os.path.join(tmp, "labels_doc.json")
        json.dump({"version": 1, "labels": {"side": "left", "size": 15, "font": "serif"},
                   "objects": {atlas_root + "11_left_caudate_nucleus": {"label": "Nucleus caudatus"},
                               atlas_root + "12_left_putamen": {"label": True}}},
                  open(doc_json, "w"))
        doc_svg = os.path.join(tmp, "labels_doc.svg")
        doc_common = ["render", atlas, "--effects", doc_json, "--orientation", "RAS", "--view", "left",
                      "--size", "1000x700"]
        rc, _, stderr = run(*doc_common, "-o", doc_svg, "--quiet")
        got = re.findall(r'<text x="([0-9.]+)"[^>]*font-family="([^"]*)" font-size="([0-9.]+)"[^>]*>([^<]*)</text>',
                         open(doc_svg).read()) if rc == 0 else []
        check(rc == 0 and sorted(t for _, _, _, t in got) == ["Nucleus caudatus", "left putamen"] and
              all(f == "serif" and float(z) == 15 and float(x) < 500 for x, f, z, _ in got),
              "labels from a scene document (%s %r)" % (stderr, got))
        rc, _, stderr = run(*doc_common, "--labels", "--label-size", "9", "-o", doc_svg, "--quiet")
        got = re.findall(r'font-size="([0-9.]+)"[^>]*>([^<]*)</text>', open(doc_svg).read()) if rc == 0 else []
        check(rc == 0 and len(got) > 10 and ("9", "Nucleus caudatus") in got and
              all(z == "9" for z, _ in got), "--labels with a document's texts (%s %r)" % (stderr, got[:3]))
        json.dump({"objects": {atlas_root + "12_left_putamen": {"label": 7}}}, open(doc_json, "w"))
        expect_error("a label that is a number", [*doc_common, "-o", doc_svg],
                     "objects." + atlas_root + "12_left_putamen.label")
        json.dump({"objects": {atlas_root + "12_left_putamenn": {"label": True}}}, open(doc_json, "w"))
        expect_error("a label for a misspelt object", [*doc_common, "-o", doc_svg], "12_left_putamenn")
        expect_error("--labels= without a pattern", ["render", atlas, "--labels=", "-o", doc_svg],
                     "--labels", code=2)
        expect_error("--labels PATTERN that matches nothing", ["render", atlas, "--labels", "*nothing*",
                     "-o", doc_svg], "'*nothing*' matches no object", code=2)
        for ext in ("pdf", "png"):
            out = os.path.join(tmp, "labels." + ext)
            rc, _, stderr = run(*common, "-o", out, "--quiet")
            check(rc == 0 and os.path.getsize(out) > 1000, "labels as %s (%s)" % (ext, stderr))

    # Suggestive contours: none by default, some on the bunny with --suggestive-contours.
    bunny = os.path.join(DATA, "meshes", "stanford_bunny.ply") if DATA else ""
    if bunny and os.path.exists(bunny):
        found = {}
        for what, extra in {"none": [], "with": ["--suggestive-contours"]}.items():
            st_json = os.path.join(tmp, "sc_%s.json" % what)
            rc, _, stderr = run("render", bunny, "--view", "front", *extra, "--stats", st_json, "--quiet")
            check(rc == 0, "bunny %s (%s)" % (what, stderr))
            found[what] = json.load(open(st_json))["edge_types"].get("suggestive_contour", 0) if rc == 0 else -1
        check(found["none"] == 0 and found["with"] > 100, "suggestive contours by option (%r)" % found)

    # Styles: named styles and style files; strokes in image space; frame coherence.
    strokes_vtp = os.path.join(tmp, "strokes.vtp")
    sk_svg = os.path.join(tmp, "sketchy.svg")
    rc, _, stderr = run("render", EXAMPLE, "-o", sk_svg, "--style", "sketchy", "--strokes",
                        strokes_vtp, "--quiet", "--size", "600x400")
    check(rc == 0, "sketchy render " + stderr)
    reader.SetFileName(strokes_vtp)
    reader.Update()
    st = reader.GetOutput()
    for name in ("PathId", "StrokeIndex", "Width", "Color"):
        check(st.GetPointData().GetArray(name) is not None, "strokes.vtp point array " + name)
    ks = st.GetCellData().GetArray("StrokeIndex")
    check(ks is not None and ks.GetRange() == (0.0, 1.0), "two strokes per path")
    x0, x1, y0, y1, _, _ = st.GetBounds()
    check(x0 > -20 and x1 < 620 and y0 > -20 and y1 < 420, "strokes in image coordinates")
    again = os.path.join(tmp, "sketchy2.svg")
    run("render", EXAMPLE, "-o", again, "--style", "sketchy", "--quiet", "--size", "600x400")
    check(open(sk_svg).read() == open(again).read(), "same scene, camera, frame: identical SVG")
    # The number of threads changes nothing in the drawing.
    one, two = os.path.join(tmp, "one.svg"), os.path.join(tmp, "two.svg")
    for path, n in ((one, "1"), (two, "2")):
        run("render", EXAMPLE, "-o", path, "--threads", n, "--style", "sketchy", "--hidden",
            "dashed", "--effects", joints, "--quiet")
    check(open(one).read() == open(two).read(), "identical drawings with 1 and 2 threads")
    style_file = os.path.join(tmp, "mystyle.json")
    json.dump({"base": "sketchy", "interpolation": "bspline", "strokes": 2, "randomness": 1.5,
               "color": [0.2, 0.2, 0.6]}, open(style_file, "w"))
    f0, f1 = os.path.join(tmp, "f0.svg"), os.path.join(tmp, "f1.svg")
    run("render", EXAMPLE, "-o", f0, "--style", style_file, "--frame", "0", "--quiet")
    rc, _, stderr = run("render", EXAMPLE, "-o", f1, "--style", style_file, "--frame", "1",
                        "--quiet")
    check(rc == 0 and open(f0).read() != open(f1).read(), "randomness differs between frames")
    check("#333399" in open(f0).read(), "style colour in the SVG")
    # Per-object styles and settings in a scene file, with --split-parts.
    scene = os.path.join(tmp, "scene.json")
    json.dump({"version": 1, "styles": {"foot_bones_26/part 15": "calligraphic",
                                        "foot_bones_26/part 9": {"base": "clean",
                                                                 "interpolation": "chordal_spline"}},
               "objects": {"foot_bones_26/part 3": {"width": 0},
                           "foot_bones_26/part 9": {"morph_to": "sketchy", "morph_weight": 0.7}}},
              open(scene, "w"))
    parts_svg = os.path.join(tmp, "parts.svg")
    rc, _, stderr = run("render", EXAMPLE, "--split-parts", "-o", parts_svg, "--effects", scene,
                        "--quiet")
    text = open(parts_svg).read() if rc == 0 else ""
    check(rc == 0 and 'inkscape:label="foot_bones_26/part 15 visible"' in text, "parts " + stderr)
    check('id="object-2-visible"' not in text, "width 0 hides part 3")
    morph = os.path.join(tmp, "morph.json")
    json.dump({"morph": {"from": {"base": "clean", "interpolation": "chordal_spline"},
                         "to": "sketchy", "weight": 0.5}}, open(morph, "w"))
    rc, _, stderr = run("render", EXAMPLE, "-o", os.path.join(tmp, "morph.svg"), "--style", morph,
                        "--quiet")
    check(rc == 0, "morphed style " + stderr)
    json.dump({"morph": {"from": "clean", "to": "sketchy", "weight": 0.5}}, open(morph, "w"))
    expect_error("morph of different interpolations", ["render", EXAMPLE, "-o",
                 os.path.join(tmp, "nomorph.svg"), "--style", morph], "interpolation", code=2,
                 out=os.path.join(tmp, "nomorph.svg"))
    bad_style = os.path.join(tmp, "badstyle.json")
    json.dump({"base": "sketchy", "interpolation": "wobbly"}, open(bad_style, "w"))
    out = os.path.join(tmp, "badstyle.svg")
    expect_error("bad style value", ["render", EXAMPLE, "-o", out, "--style", bad_style],
                 "interpolation", code=2, out=out)
    expect_error("unknown style", ["render", EXAMPLE, "-o", out, "--style", "fuzzy"], "fuzzy",
                 code=2, out=out)

    # Bad input.
    out = os.path.join(tmp, "bad.svg")
    expect_error("missing mesh", ["render", os.path.join(tmp, "nope.ply"), "-o", out],
                 "nope.ply", out=out)
    garbage = os.path.join(tmp, "garbage.ply")
    open(garbage, "wb").write(b"this is not a PLY file\n" * 20)
    expect_error("malformed PLY", ["render", garbage, "-o", out], "garbage.ply", out=out)
    truncated = os.path.join(tmp, "truncated.ply")
    blob = open(EXAMPLE, "rb").read()
    open(truncated, "wb").write(blob[: len(blob) // 3])
    expect_error("truncated PLY", ["render", truncated, "-o", out], "truncated", out=out)
    if os.path.isdir(DATA):
        stl = os.path.join(tmp, "cut.stl")
        blob = open(os.path.join(DATA, "meshes", "mcad_spur_gears_soup.stl"), "rb").read()
        open(stl, "wb").write(blob[:3000])
        expect_error("truncated STL", ["render", stl, "-o", out], "cut.stl", out=out)
        glb = os.path.join(tmp, "cut.glb")
        open(glb, "wb").write(open(os.path.join(DATA, "gltf", "Fox.glb"), "rb").read()[:300])
        expect_error("truncated GLB", ["render", glb, "-o", out], "cut.glb", out=out)
    # PLY files VTK's reader would index out of bounds or misread: refused by our check,
    # ASCII and binary, before VTK sees them.
    import struct

    def ply(body_vertices, faces, header_extra="", fmt="ascii", count="uchar", item="int",
            vertex_props="property float x\nproperty float y\nproperty float z\n", face_name="vertex_indices"):
        head = ("ply\nformat %s 1.0\n%selement vertex %d\n%selement face %d\n"
                "property list %s %s %s\nend_header\n" %
                (fmt if fmt == "ascii" else "binary_little_endian", header_extra, len(body_vertices),
                 vertex_props, len(faces), count, item, face_name))
        if fmt == "ascii":
            return (head + "".join("%g %g %g\n" % v for v in body_vertices) +
                    "".join(" ".join(str(x) for x in [len(f)] + list(f)) + "\n" for f in faces)).encode()
        cfmt = {"uchar": "B", "char": "b", "int": "i"}[count]
        ifmt = {"int": "i", "uint": "I", "short": "h"}[item]
        return head.encode() + b"".join(struct.pack("<3f", *v) for v in body_vertices) + b"".join(
            struct.pack("<" + cfmt, len(f) if count != "char" else -1) + struct.pack("<%d%s" % (len(f), ifmt), *f)
            for f in faces)

    tri = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    bad_plies = {
        "index_ascii": ply(tri, [(0, 1, 7)]),
        "index_binary": ply(tri, [(0, 1, 70000)], fmt="binary"),
        "negative_index": ply(tri, [(0, 1, -2)], fmt="binary"),
        "signed_count": ply(tri, [(0, 1, 2)], fmt="binary", count="char"),
        "no_xyz": ply(tri, [(0, 1, 2)], vertex_props="property float u\nproperty float v\nproperty float w\n"),
        "face_list_name": ply(tri, [(0, 1, 2)], face_name="corners"),
        "long_line": ply(tri, [(0, 1, 2)], header_extra="comment " + "x" * 5000 + "\n"),
        "odd_name": ply(tri, [(0, 1, 2)], header_extra="element \x01\x02 0\n"),
    }
    for name, data in bad_plies.items():
        path = os.path.join(tmp, "bad_%s.ply" % name)
        open(path, "wb").write(data)
        expect_error("PLY " + name, ["render", path, "-o", out], "bad_%s.ply" % name, out=out)
    # Coordinates single-precision rays cannot trace: beyond 1e18 refused; a mesh in the
    # denormal range draws without reaching Embree's asserts.
    far = os.path.join(tmp, "far.ply")
    open(far, "wb").write(ply([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1e20, 0, 0), (1e20 + 1e6, 0, 0), (1e20, 1e6, 0)],
                              [(0, 1, 2), (3, 4, 5)]))
    expect_error("coordinates beyond 1e18", ["render", far, "-o", out], "1e18", out=out)
    # Points so far apart that no camera in double precision frames them: said so (the
    # named view's framing once gave a NaN camera here), not blamed on --up.
    unframable = os.path.join(tmp, "unframable.ply")
    open(unframable, "wb").write(ply([(-1.7e308, -1.7e308, 0), (1.7e308, 1.7e308, 0), (1.7e308, -1.7e308, 1e308)],
                                     [(0, 1, 2)], vertex_props="property double x\nproperty double y\n"
                                     "property double z\n"))
    expect_error("points too far apart to frame", ["render", unframable, "-o", out], "cannot be framed",
                 out=out)
    # A model 1e-25 across needs a camera closer than VTK's least distance (1e-20): said so
    # (its lines were drawn off the image); 1e-15 across is framed as at unit size.
    for scale, framed in ((1e-25, False), (1e-15, True), (1.0, True)):
        small = os.path.join(tmp, "small_%g.ply" % scale)
        open(small, "wb").write(ply([(scale * x, scale * y, scale * z) for x, y, z in tet], tris,
                                    vertex_props="property double x\nproperty double y\nproperty double z\n"))
        if not framed:
            expect_error("a model 1e-25 across", ["render", small, "-o", out], "too close together", out=out)
            continue
        rc, _, stderr = run("render", small, "-o", small + ".svg", "--quiet")
        check(rc == 0, "a model %g across is drawn (%s)" % (scale, stderr))
    check(open(os.path.join(tmp, "small_1e-15.ply.svg")).read() == open(os.path.join(tmp, "small_1.ply.svg")).read()
          .replace("small_1", "small_1e-15"), "a model 1e-15 across is drawn as at unit size")
    tiny = os.path.join(tmp, "tiny.ply")
    open(tiny, "wb").write(ply([(0, 0, 0), (1e-42, 0, 0), (0, 1e-42, 0), (0, 0, 1e-42)],
                               [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)], fmt="binary"))
    rc, _, stderr = run("render", tiny, "-o", os.path.join(tmp, "tiny.svg"), "--quiet")
    check(rc in (0, 1) and "illustrate: error" in stderr or rc == 0,
          "denormal mesh: a drawing or an error, no crash (%d %s)" % (rc, stderr))
    nan = os.path.join(tmp, "nan.ply")
    open(nan, "w").write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n")
    expect_error("NaN coordinate", ["render", nan, "-o", out], "nan.ply", out=out)
    expect_error("NaN coordinate's polygon", ["render", nan, "-o", out],
                 "point 1 (a corner of polygon 0) has a NaN", out=out)
    empty = os.path.join(tmp, "empty.ply")
    open(empty, "w").write("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 0\n"
                           "property list uchar int vertex_indices\nend_header\n")
    expect_error("empty mesh", ["render", empty, "-o", out], "empty.ply", out=out)
    badcam = os.path.join(tmp, "badcam.json")
    json.dump({"position": [1, 2, 3], "focal_point": [1, 2, 3]}, open(badcam, "w"))
    # A drawing estimated to need more memory than is allowed fails before the heavy
    # stages, saying both numbers; within the allowance it draws.
    expect_error("more memory than allowed", ["render", EXAMPLE, "-o", out, "--max-memory", "0.01"],
                 "needs about 0.0", out=out)
    rc, _, stderr = run("render", EXAMPLE, "-o", out, "--max-memory", "1", "--quiet")
    check(rc == 0 and os.path.exists(out), "a drawing within --max-memory (%s)" % stderr)
    os.remove(out)
    expect_error("degenerate camera", ["render", EXAMPLE, "-o", out, "--camera", badcam],
                 "badcam.json", out=out)
    open(badcam, "w").write("{\"position\": [1, 2")
    expect_error("malformed camera", ["render", EXAMPLE, "-o", out, "--camera", badcam],
                 "badcam.json", out=out)
    json.dump({"position": [1, 2, 3], "focal_point": [0, 0, 0], "zoom": 2}, open(badcam, "w"))
    expect_error("unknown camera key", ["render", EXAMPLE, "-o", out, "--camera", badcam],
                 "zoom", out=out)
    expect_error("unknown output extension",
                 ["render", EXAMPLE, "-o", os.path.join(tmp, "bad.xyz")], "bad.xyz",
                 out=os.path.join(tmp, "bad.xyz"))
    odd = os.path.join(tmp, "mesh.abc")
    open(odd, "w").write("x")
    expect_error("unknown mesh extension", ["render", odd, "-o", out], "mesh.abc", out=out)
    missing_dir = os.path.join(tmp, "no", "such", "dir", "out.svg")
    expect_error("missing output folder", ["render", EXAMPLE, "-o", missing_dir], "out.svg")
    expect_error("bad size", ["render", EXAMPLE, "-o", out, "--size", "0x10"], "--size",
                 code=2, out=out)
    expect_error("unknown view", ["render", EXAMPLE, "-o", out, "--view", "diagonal"],
                 "diagonal", code=2, out=out)

# A model of 1e-20 units draws (depth tests and node merging are relative; it drew
# nothing): at least the unit model's paths (visibility may split them differently).
octa_dir = tempfile.mkdtemp(prefix="illustrate-octa-")
for scale in (1.0, 1e-20):
    octa = os.path.join(octa_dir, "octa_%g.ply" % scale)
    v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    f = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    open(octa, "w").write("ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 8\nproperty list uchar int vertex_indices\n"
                          "end_header\n" + "".join("%r %r %r\n" % tuple(scale * c for c in p) for p in v)
                          + "".join("3 %d %d %d\n" % t for t in f))
    rc, _, stderr = run("render", octa, "-o", octa + ".svg", "--quiet")
    paths = open(octa + ".svg").read().count("<path") if rc == 0 else -1
    if scale == 1.0:
        unit_paths = paths
    check(rc == 0 and paths > 0 and paths >= unit_paths,
          "an octahedron of %g units draws %d paths (%d at one unit; %s)" % (scale, paths, unit_paths, stderr))
shutil.rmtree(octa_dir, ignore_errors=True)

# SIGTERM and SIGINT at any moment of an animation (frames written under temporary names,
# renamed when whole) or of a render over an earlier drawing: no temporary file is left,
# every frame on disk is whole, the earlier drawing is either untouched or whole.
import signal
import time
reveal = os.path.join(os.path.dirname(os.path.abspath(EXAMPLE)), "..", "Animation", "foot_reveal.json")
if os.path.exists(reveal):
    for k, (sig, delay) in enumerate([(signal.SIGTERM, 0.3), (signal.SIGINT, 0.6),
                                      (signal.SIGTERM, 1.0), (signal.SIGINT, 0.05)]):
        folder = tempfile.mkdtemp(prefix="illustrate-signal-")
        frames = os.path.join(folder, "f_%04d.svg")
        p = subprocess.Popen([ILLUSTRATE, "animate", EXAMPLE, reveal, "--fps", "400", "-o", frames,
                              "--size", "600x600", "--quiet"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE)
        time.sleep(delay)
        p.send_signal(sig)
        _, err = p.communicate(timeout=120)
        names = os.listdir(folder)
        left = [n for n in names if not (n.startswith("f_") and n.endswith(".svg"))]
        whole = all(open(os.path.join(folder, n), "rb").read().rstrip().endswith(b"</svg>")
                    for n in names if n not in left)
        check(p.returncode != 0 and not left and whole,
              "signal %d after %.2f s: exit %d, left %s, frames whole %s (%s)"
              % (sig, delay, p.returncode, left[:3], whole, err.decode(errors="replace")[-200:]))
        shutil.rmtree(folder, ignore_errors=True)
    # An animated GIF: its folder of frames and its assembly go too.
    for delay in (0.3, 1.5):
        folder = tempfile.mkdtemp(prefix="illustrate-signal-")
        p = subprocess.Popen([ILLUSTRATE, "animate", EXAMPLE, reveal, "--fps", "400", "-o",
                              os.path.join(folder, "a.gif"), "--size", "64x64", "--quiet"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=120)
        left = os.listdir(folder)
        whole = left == ["a.gif"] and open(os.path.join(folder, "a.gif"), "rb").read().endswith(b";")
        check(left == [] or whole,  # a signal after the rename leaves the whole GIF
              "GIF interrupted after %.1f s: left %s" % (delay, left[:3]))
        shutil.rmtree(folder, ignore_errors=True)
    folder = tempfile.mkdtemp(prefix="illustrate-signal-")
    drawing = os.path.join(folder, "drawing.png")
    rc, _, _ = run("render", EXAMPLE, "-o", drawing, "--size", "300x300", "--quiet")
    before = open(drawing, "rb").read()
    for delay in (0.05, 0.2, 0.4):
        p = subprocess.Popen([ILLUSTRATE, "render", EXAMPLE, "-o", drawing, "--size", "6000x6000",
                              "--style", "sketchy", "--quiet"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        time.sleep(delay)
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=120)
        now = open(drawing, "rb").read()
        check(sorted(os.listdir(folder)) == ["drawing.png"] and
              (now == before or (now.startswith(b"\x89PNG") and b"IEND" in now[-12:])),
              "render interrupted after %.2f s: files %s, drawing %s" % (
                  delay, os.listdir(folder), "untouched" if now == before else "replaced"))
    shutil.rmtree(folder, ignore_errors=True)

print("TestIllustrateCLI: %d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
