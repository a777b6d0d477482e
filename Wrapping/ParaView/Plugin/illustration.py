"""Helpers for the Illustration plug-in in pvpython and pvbatch.

    from paraview.simple import *
    LoadPlugin(".../Illustration.so", remote=False, ns=globals())
    import illustration
    scene = GroupDatasets(Input=[PLYReader(FileNames=["mesh.ply"])])
    scene.UpdatePipeline()
    drawing = illustration.LineDrawing(scene, hidden="Dashed")
    illustration.FrameView(drawing.view, scene.GetDataInformation().GetBounds())
    drawing.write("drawing.svg")

The stages are ordinary proxies of the plug-in (IllustrationSceneSurface,
IllustrationFeatureLines, IllustrationLinePaths, IllustrationLineVisibility,
IllustrativeEffects, IllustrationLineStyles and the LineDrawingWriter); these helpers
only wire them as `illustrate` and vtkillustration.pipeline do, share one view between
them, and make the effect and style proxies that ParaView's menus do not list.
"""
from paraview import servermanager
from paraview import simple

_VIEW_STAGES = ("lines", "visibility", "effects", "strokes")


def _group_cycle(group):
    """The effect groups (SM proxies) below `group` through their Effects, up to and
    including `group` itself when the hierarchy returns to it; None without a cycle."""
    def children(proxy):
        prop = proxy.GetProperty("Effects") if proxy.GetXMLName() == "EffectGroup" else None
        return [prop.GetProxy(i) for i in range(prop.GetNumberOfProxies())] if prop else []
    path, seen = [], set()

    def visit(proxy):
        for child in children(proxy):
            if child is None:
                continue
            if child == group:
                return path + [child]
            if child.GetGlobalID() in seen:
                continue
            seen.add(child.GetGlobalID())
            path.append(child)
            found = visit(child)
            if found:
                return found
            path.pop()
        return None
    return visit(group)


class EffectCycleError(RuntimeError):
    """An effect group's Effects would make the effect hierarchy a cycle (a RuntimeError:
    paraview.servermanager replaces a ValueError's message by a generic one)."""


def _refuse_group_cycles(update):
    """Wrap ProxyProperty._UpdateProperty so that an effect group's Effects that would make
    the hierarchy a cycle are refused (EffectCycleError) before ParaView pushes them:
    ParaView's proxy layer writes the proxies a property names, and their properties'
    proxies in turn, so a cycle recursed until the process crashed."""
    def checked(self):
        proxy = self.Proxy.SMProxy if self.Proxy is not None else None
        if (proxy is not None and proxy.GetXMLGroup() == "illustration_effects" and
                proxy.GetXMLName() == "EffectGroup" and
                self.SMProperty == proxy.GetProperty("Effects")):
            cycle = _group_cycle(proxy)
            if cycle:
                # Drop the children through which the hierarchy returns to this group.
                first = cycle[0]
                while self.SMProperty.IsProxyAdded(first):
                    self.SMProperty.RemoveProxy(first)
                update(self)
                raise EffectCycleError("an effect group cannot contain itself: its Effects would "
                                 "make the effect hierarchy a cycle (through %d group(s)); "
                                 "that effect was left out" % len(cycle))
        return update(self)
    checked._illustration_checked = True
    return checked


class ListError(RuntimeError):
    """A list property of the plug-in (per-object settings, label texts, attribute
    ranges) that does not hold whole entries of the right kinds (a RuntimeError, as
    EffectCycleError is, so that paraview.servermanager keeps its message)."""


# The plug-in's list properties: (XML name) -> the kinds of one entry: "name", "number"
# (a finite number), "mode" (0 to 3).
_LISTS = {
    "ObjectWidths": ("name", "number"),
    "ObjectSaturations": ("name", "number"),
    "ObjectColors": ("name", "number", "number", "number"),
    "ObjectHiddenLineModes": ("name", "mode"),
    "ObjectLabelTexts": ("name", "name"),
    "AttributeRanges": ("name", "number", "number"),
}


def _list_problem(values, kinds):
    """Why `values` (strings) are not whole entries of `kinds`, or None."""
    import math
    if len(values) % len(kinds):
        return "%d values are not whole entries of %d (%s)" % (
            len(values), len(kinds), ", ".join(kinds))
    for i, value in enumerate(values):
        kind = kinds[i % len(kinds)]
        if kind == "name":
            continue
        try:
            number = float(value)
        except ValueError:
            return "entry %d: %r is not a number" % (i // len(kinds) + 1, value)
        if not math.isfinite(number) or (kind == "mode" and number not in (0, 1, 2, 3)):
            return "entry %d: %r is not %s" % (
                i // len(kinds) + 1, value, "a mode 0-3" if kind == "mode" else "finite")
    return None


def _refuse_bad_lists(update):
    """Wrap VectorProperty._UpdateProperty so that the plug-in's list properties are
    checked before ParaView pushes them (which drops a partial entry, or one that is not a
    number, without a message): a bad list is cleared and ListError raised."""
    def checked(self):
        proxy = self.Proxy.SMProxy if self.Proxy is not None else None
        name = self.SMProperty.GetXMLName() if self.SMProperty is not None else None
        if (proxy is not None and name in _LISTS and
                proxy.GetXMLName() in ("IllustrationLineStyles", "IllustrativeEffects",
                                       "LineDrawingWriter")):
            values = [self.SMProperty.GetElement(i)
                      for i in range(self.SMProperty.GetNumberOfElements())]
            problem = _list_problem(values, _LISTS[name])
            if problem:
                self.SMProperty.SetNumberOfElements(0)
                update(self)
                raise ListError("%s: %s; the list was cleared" % (name, problem))
        return update(self)
    checked._illustration_checked = True
    return checked


if not getattr(servermanager.VectorProperty._UpdateProperty, "_illustration_checked", False):
    servermanager.VectorProperty._UpdateProperty = _refuse_bad_lists(
        servermanager.VectorProperty._UpdateProperty)

if not getattr(servermanager.ProxyProperty._UpdateProperty, "_illustration_checked", False):
    servermanager.ProxyProperty._UpdateProperty = _refuse_group_cycles(
        servermanager.ProxyProperty._UpdateProperty)


def _new_proxy(group, name, **properties):
    """A new registered proxy of `group`/`name` with `properties` set."""
    pxm = servermanager.ProxyManager()
    smproxy = pxm.SMProxyManager.NewProxy(group, name)
    if smproxy is None:
        raise ValueError("the Illustration plug-in has no %s proxy %r" % (group, name))
    proxy = servermanager._getPyProxy(smproxy)
    smproxy.UnRegister(None)
    pxm.RegisterProxy(group, "%s%d" % (name, smproxy.GetGlobalID()), proxy)
    for key, value in properties.items():
        setattr(proxy, key, value)
    return proxy


def _stage(name, *inputs, **properties):
    """A new pipeline proxy of the plug-in, registered as paraview.simple's constructors
    register theirs (LoadPlugin adds those constructors to the caller's namespace, not
    to paraview.simple, which this module reads)."""
    create = getattr(simple, name, None) or simple._create_func(name, servermanager.filters)
    return create(*inputs, **properties)


def Effect(kind, **properties):
    """A new effect proxy: kind is SphereEffect, BoxEffect, PlaneSweepEffect,
    ImplicitFunctionEffect, CameraEffect, LitVolumeEffect, DepthCueEffect or EffectGroup
    (whose Effects property takes the children)."""
    return _new_proxy("illustration_effects", kind, **properties)


def Style(**properties):
    """A new line style proxy (vtkLineStyle: ControlVertices, Interpolation, Width, ...)."""
    return _new_proxy("illustration_styles", "LineStyle", **properties)


def ShareView(view, *stages):
    """Give every stage that has a View the same drawing view (a View property's value);
    stages without one (Scene Surface, Line Paths) and None are skipped."""
    for stage in stages:
        if stage is not None and stage.GetProperty("View") is not None:
            stage.View = view


def FollowRenderView(view, render_view, image_size=None):
    """Set the drawing view's camera and image size from a ParaView render view (its
    active camera; image_size defaults to the render view's ViewSize)."""
    camera = render_view.GetActiveCamera()
    view.Camera.Position = list(camera.GetPosition())
    view.Camera.FocalPoint = list(camera.GetFocalPoint())
    view.Camera.ViewUp = list(camera.GetViewUp())
    view.Camera.ViewAngle = camera.GetViewAngle()
    view.Camera.ParallelProjection = camera.GetParallelProjection()
    view.Camera.ParallelScale = camera.GetParallelScale()
    view.Camera.ClippingRange = list(camera.GetClippingRange())
    view.ImageSize = list(image_size if image_size is not None else render_view.ViewSize)


def FrameView(view, bounds, towards_eye=(1.0, 1.0, 1.0), up=(0.0, 0.0, 1.0), size=(1024, 768),
              view_angle=30.0):
    """Frame `bounds` (xmin, xmax, ymin, ymax, zmin, zmax; a proxy's
    GetDataInformation().GetBounds(), which covers every process's piece) in a perspective
    view from the direction `towards_eye`, its bounding sphere filling the smaller side of
    an image of `size` pixels. No render view needed: pvbatch under MPI without X."""
    import math
    bounds = [float(b) for b in bounds]
    if len(bounds) != 6 or not all(math.isfinite(b) and abs(b) < 1e30 for b in bounds) or \
            any(bounds[2 * k] > bounds[2 * k + 1] for k in range(3)):
        raise ValueError("FrameView: no bounds to frame (%s): an empty scene, or a proxy not "
                         "updated yet (call UpdatePipeline() first)" % (bounds,))
    center = [(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)))
    norm = math.sqrt(sum(c * c for c in towards_eye))
    if not radius > 0 or not norm > 0:
        raise ValueError("FrameView: empty bounds or a zero direction")
    half = math.radians(view_angle) / 2
    aspect = size[0] / size[1]
    fit = half if aspect >= 1 else math.atan(math.tan(half) * aspect)
    distance = radius / math.sin(fit)
    view.Camera.FocalPoint = center
    view.Camera.Position = [center[k] + distance * towards_eye[k] / norm for k in range(3)]
    view.Camera.ViewUp = list(up)
    view.Camera.ViewAngle = view_angle
    view.Camera.ParallelProjection = 0
    view.Camera.ClippingRange = [max(distance - radius, 1e-3 * radius), distance + radius]
    view.ImageSize = list(size)


def LinkRenderView(view, render_view, image_size=None):
    """Keep the drawing view on a render view's camera: FollowRenderView now and after
    every change of that camera (an observer of the render view's active camera, so the
    drawing follows the user's rotations in the GUI and the camera keyframes of ParaView's
    animation). Returns the observer's tag, for UnlinkRenderView."""
    FollowRenderView(view, render_view, image_size)
    camera = render_view.GetActiveCamera()

    def follow(*_):
        FollowRenderView(view, render_view, image_size)

    return camera.AddObserver("ModifiedEvent", follow)


def UnlinkRenderView(render_view, tag):
    """Stop what LinkRenderView(..., render_view) returned `tag` for."""
    render_view.GetActiveCamera().RemoveObserver(tag)


def CameraDocument(view):
    """The drawing view's camera as the `camera` object of a scene document (the
    illustrate command's --camera file)."""
    cam = view.Camera
    return {"position": list(cam.Position), "focal_point": list(cam.FocalPoint),
            "view_up": list(cam.ViewUp), "view_angle": cam.ViewAngle,
            "parallel": bool(cam.ParallelProjection), "parallel_scale": cam.ParallelScale}


def ColorMap(colors):
    """A colour map for the Color attribute: `colors` itself when it is a proxy, else a
    ParaView colour map (PVLookupTable) through the [t, r, g, b, ...] points given, t
    from 0 to 1 (the influence), r, g, b from 0 to 1."""
    if hasattr(colors, "SMProxy"):
        return colors
    points = [float(v) for v in colors]
    if len(points) < 8 or len(points) % 4:
        raise ValueError("colors: [t, r, g, b, ...] for at least two points, got %d numbers"
                         % len(points))
    lut = servermanager.rendering.PVLookupTable()
    lut.ColorSpace = "RGB"
    lut.Discretize = 0
    lut.RGBPoints = points
    return lut


class LineDrawing:
    """The whole chain on `source` (a polygonal mesh or multiblock of meshes): attributes
    surface, lines, paths, visibility, effects (only with `effect`), strokes, and view
    (the one drawing view every stage shares). `hidden`: Omit, Dashed, Faint or Dashed
    Faint; `style`: a Style() for every object; `attribute_ranges`: {name: (base,
    maximum)} for the attributes the effect drives; `view`: a drawing view to share
    (another LineDrawing's), by default the feature-line stage's own; `colors`: for an
    effect that drives Color, a ParaView colour map (a lookup_tables proxy such as
    GetColorTransferFunction(...)) or [t, r, g, b, ...] points over t in [0, 1], from
    which one is made."""

    def __init__(self, source, effect=None, hidden="Omit", style=None, attribute_ranges=None,
                 view=None, colors=None):
        self.surface = _stage("IllustrationSceneSurface", Input=source)
        self.lines = _stage("IllustrationFeatureLines", Input=self.surface)
        self.view = view if view is not None else self.lines.View
        self.paths = _stage("IllustrationLinePaths", Input=self.lines)
        self.visibility = _stage("IllustrationLineVisibility", 
            Input=self.paths, Occluders=self.surface)
        last = self.visibility
        self.effects = None
        if effect is not None:
            self.effects = _stage("IllustrativeEffects", Input=last, Surface=self.surface)
            self.effects.Effect = effect
            if attribute_ranges:
                flat = []
                for name, (base, maximum) in attribute_ranges.items():
                    flat += [name, str(base), str(maximum)]
                self.effects.AttributeRanges = flat
            if colors is not None:
                self.effects.ColorTransferFunction = ColorMap(colors)
            last = self.effects
        self.strokes = _stage("IllustrationLineStyles", Input=last)
        self.strokes.HiddenLineMode = hidden
        if style is not None:
            self.strokes.DefaultStyle = style
        ShareView(self.view, *[getattr(self, n) for n in _VIEW_STAGES])

    @property
    def stages(self):
        """(name, proxy) of every stage, in order."""
        names = ("surface", "lines", "paths", "visibility", "effects", "strokes")
        return [(n, getattr(self, n)) for n in names if getattr(self, n) is not None]

    def write(self, filename, **properties):
        """Write the drawing (SVG, PDF, EPS, PNG or TIFF, from the extension); returns
        the writer proxy. Raises RuntimeError when nothing was written (the errors
        printed before say why), and when a stage fails while it draws (ParaView runs the
        stages after a failed one, which then write an empty page: that file is removed
        and the stage's error is the exception's message). A stage that failed in an
        earlier update and has not changed since does not run again: its error was
        printed then, and the page is written empty."""
        import os
        extension = os.path.splitext(filename)[1].lower()
        if extension not in (".svg", ".pdf", ".eps", ".png", ".tif", ".tiff"):
            raise ValueError("%s: a drawing is .svg, .pdf, .eps, .png, .tif or .tiff" % filename)
        before = os.stat(filename).st_mtime_ns if os.path.exists(filename) else None
        # The stages' errors (this process's: rank 0's under MPI) are collected from here
        # on: making the writer already runs the pipeline (for its data information).
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING
        errors, watched = [], []

        @calldata_type(VTK_STRING)
        def noted(obj, event, message):
            errors.append(str(message).strip())
        for _, stage in self.stages:
            algorithm = stage.GetClientSideObject()
            if algorithm is not None:
                watched.append((algorithm, algorithm.AddObserver("ErrorEvent", noted)))
        try:
            writer = simple.CreateWriter(filename, self.strokes)
            if writer is None or writer.GetXMLName() != "LineDrawingWriter":
                raise RuntimeError(
                    "%s: no line-drawing writer (is the plug-in loaded?)" % filename)
            writer.View = self.view
            for key, value in properties.items():
                setattr(writer, key, value)
            writer.UpdatePipeline()
        finally:
            for algorithm, tag in watched:
                algorithm.RemoveObserver(tag)
        written = os.path.exists(filename) and os.stat(filename).st_mtime_ns != before
        if errors:
            if written:
                os.remove(filename)
            raise RuntimeError("%s: not written, a stage failed: %s" % (filename, errors[0]))
        if not written:
            raise RuntimeError("%s: nothing was written (see the errors above)" % filename)
        return writer
