# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Reading meshes: whatever VTK's readers of this build handle, as one
vtkUnstructuredGrid, at a chosen time step."""

import os
import re

from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkUnstructuredGrid, vtkDataSet
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

from .errors import UserError, ErrorCollector, first_line


def is_openfoam(path):
    """An OpenFOAM case: its directory, its .foam file or its system/controlDict."""
    return (os.path.isdir(path) or os.path.splitext(path)[1].lower() == ".foam"
            or os.path.basename(path) == "controlDict")


def openfoam_case_dir(path):
    """The case directory of an OpenFOAM path (is_openfoam)."""
    if os.path.isdir(path):
        return path
    folder = os.path.dirname(os.path.abspath(path))
    return os.path.dirname(folder) if os.path.basename(path) == "controlDict" else folder


def _check_openfoam_case(path):
    """A case vtkOpenFOAMReader can read, or a one-line error on what is missing (the
    reader itself fails with a pipeline message, or gives an empty output)."""
    case = openfoam_case_dir(path)
    if not os.path.isfile(os.path.join(case, "system", "controlDict")):
        raise UserError("cannot read '%s': a directory that is not an OpenFOAM case (no system/controlDict)" % path)
    mesh = os.path.join(case, "constant", "polyMesh")
    missing = [f for f in ("points", "faces", "owner") if not os.path.isfile(os.path.join(mesh, f))
               and not os.path.isfile(os.path.join(mesh, f + ".gz"))]
    if missing:
        decomposed = any(d.startswith("processor") for d in os.listdir(case))
        raise UserError("cannot read '%s': an OpenFOAM case without a mesh (no constant/polyMesh/%s)%s"
                        % (path, missing[0], "; it is decomposed: run reconstructPar first" if decomposed else ""))


def _make_reader(path, cell_data=False):
    """The VTK reader for a path (file or OpenFOAM case directory)."""
    ext = os.path.splitext(path)[1].lower()
    if is_openfoam(path):
        from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader

        _check_openfoam_case(path)
        case = path
        if os.path.isdir(path):
            # vtkOpenFOAMReader wants a file inside the case: controlDict serves.
            case = os.path.join(path, "system", "controlDict")
        r = vtkOpenFOAMReader()
        r.SetFileName(case)
        # Polyhedra as polyhedra (the mapper walks them; decomposed they would add
        # points and cells), and the reader's cell-to-point conversion, which takes the
        # boundary values on the patches (no-slip walls stay at zero velocity), unlike
        # vtkCellDataToPointData. --cell-data: the cell values alone.
        r.DecomposePolyhedraOff()
        r.SetCreateCellToPoint(0 if cell_data else 1)
        return r
    if ext == ".vtu":
        from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

        r = vtkXMLUnstructuredGridReader()
    elif ext == ".pvtu":
        from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader

        r = vtkXMLPUnstructuredGridReader()
    elif ext == ".vtm":
        from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader

        r = vtkXMLMultiBlockDataReader()
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkDataSetReader

        r = vtkDataSetReader()
    elif ext in (".e", ".ex2", ".exo", ".exii", ".g", ".gen"):
        from vtkmodules.vtkIOExodus import vtkExodusIIReader

        r = vtkExodusIIReader()
        r.SetFileName(path)
        r.UpdateInformation()
        # Every nodal and element variable, so any array can be rendered.
        for kind in (vtkExodusIIReader.NODAL, vtkExodusIIReader.ELEM_BLOCK):
            for i in range(r.GetNumberOfObjectArrays(kind)):
                r.SetObjectArrayStatus(kind, r.GetObjectArrayName(kind, i), 1)
        return r
    else:
        raise UserError("cannot read '%s': unsupported file type '%s' (.vtu, .pvtu, .vtm, .vtk, "
                        "Exodus .e/.ex2/.exo, an OpenFOAM case, .pvd, .vtm.series)" % (path, ext or "(none)"))
    r.SetFileName(path)
    return r


def time_steps(reader):
    """Time values the reader offers (empty for static data)."""
    reader.UpdateInformation()
    info = reader.GetOutputInformation(0)
    key = vtkStreamingDemandDrivenPipeline.TIME_STEPS()
    return list(info.Get(key)) if info.Has(key) else []


def _to_unstructured(data):
    """One vtkUnstructuredGrid from any dataset or composite dataset."""
    if isinstance(data, vtkUnstructuredGrid):
        return data
    from vtkmodules.vtkFiltersCore import vtkAppendFilter

    append = vtkAppendFilter()
    if isinstance(data, vtkCompositeDataSet):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            block = it.GetCurrentDataObject()
            if isinstance(block, vtkDataSet) and block.GetNumberOfCells() > 0:
                append.AddInputData(block)
            it.GoToNextItem()
    elif isinstance(data, vtkDataSet):
        append.AddInputData(data)
    if append.GetNumberOfInputConnections(0) == 0:
        return vtkUnstructuredGrid()
    append.Update()
    return append.GetOutput()


# VTK type names of XML DataArrays -> numpy integer codes (the arrays of <Cells>).
_XML_INTS = {b"Int8": "i1", b"UInt8": "u1", b"Int16": "i2", b"UInt16": "u2", b"Int32": "i4", b"UInt32": "u4",
             b"Int64": "i8", b"UInt64": "u8"}


def _attributes(text):
    return dict(re.findall(rb'([\w:]+)="([^"]*)"', text))


def _blocks(read, header, compressor):
    """The payload of one binary array: read(start, count) gives its header words or
    bytes from where it starts; VTK's header is the byte count, or for compressed data
    the block count, block size, last block size and compressed sizes."""
    import numpy as np

    size = header.itemsize
    if compressor is None:
        n = int(np.frombuffer(read(0, size), header)[0])
        return read(size, n)
    nb = int(np.frombuffer(read(0, size), header)[0])
    words = np.frombuffer(read(0, (3 + nb) * size), header).astype(np.int64)
    at, out = (3 + nb) * size, []
    for c in words[3:]:
        out.append(compressor(read(at, int(c))))
        at += int(c)
    return b"".join(out)


def _base64_payload(text, header, compressor):
    """_blocks for base64 data: the header and the data are one chunk, or for compressed
    data two (each chunk decodes alone)."""
    import base64

    import numpy as np

    size = header.itemsize
    chars = lambda n: 4 * -(-n // 3)  # noqa: E731 (base64 characters of n bytes)
    first = int(np.frombuffer(base64.b64decode(text[:chars(size)])[:size], header)[0])
    if compressor is None:
        blob = base64.b64decode(text[:chars(size + first)])
    else:
        head = chars((3 + first) * size)
        words = np.frombuffer(base64.b64decode(text[:head])[:(3 + first) * size], header)
        blob = words.tobytes() + base64.b64decode(text[head:head + chars(int(words[3:].sum()))])
    return _blocks(lambda s, n: blob[s:s + n], header, compressor)


def _xml_int_arrays(path, names):
    """The named integer DataArrays of each <Piece>'s <Cells> of a .vtu, decoded here
    (ascii, binary, appended raw or base64; zlib or lzma), and the Piece's attributes; None
    for an array in an encoding this does not decode (the reader is then trusted)."""
    import mmap

    with open(path, "rb") as f:
        try:  # mapped, not read: the appended data of a large mesh stays on disk
            data = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
        except (ValueError, OSError):  # empty
            return []
    try:
        return _xml_pieces(data, names)
    finally:
        data.close()


def _xml_pieces(data, names):
    import lzma
    import zlib

    import numpy as np

    cut = data.find(b"<AppendedData")
    end = len(data) if cut < 0 else cut
    appended = re.compile(rb"<AppendedData([^>]*)>\s*_").search(data, cut) if cut >= 0 else None
    top = re.compile(rb"<VTKFile([^>]*)>").search(data, 0, end)
    if not top:
        return []
    root = _attributes(top.group(1))
    order = "<" if root.get(b"byte_order", b"LittleEndian") == b"LittleEndian" else ">"
    header = np.dtype(order + ("u8" if root.get(b"header_type") == b"UInt64" else "u4"))
    compressor = {None: None, b"vtkZLibDataCompressor": zlib.decompress,
                  b"vtkLZMADataCompressor": lzma.decompress}.get(root.get(b"compressor"), False)
    raw_appended = appended and _attributes(appended.group(1)).get(b"encoding") == b"raw"
    pieces = []
    for piece, piece_start, piece_end in _xml_tags(data, b"Piece", 0, end):
        arrays = {}
        for _, cells_start, cells_end in _xml_tags(data, b"Cells", piece_start, piece_end):
            for tag, text_start, text_end in _xml_tags(data, b"DataArray", cells_start, cells_end):
                at = _attributes(tag)
                name, kind = at.get(b"Name", b"").decode(), _XML_INTS.get(at.get(b"type"))
                if name in names and kind is not None:
                    arrays[name] = _xml_values(at, data[text_start:text_end], np.dtype(order + kind), header,
                                               compressor, data, appended, raw_appended)
        pieces.append((_attributes(piece), arrays))
    return pieces


def _xml_tags(data, name, start, end):
    """(attributes, content start, content end) of each <name> element in data[start:end]
    (found by search, not by a regular expression over megabytes of array text)."""
    opening, closing = b"<" + name, b"</" + name + b">"
    at = data.find(opening, start, end)
    while at >= 0:
        gt = data.find(b">", at, end)
        if gt < 0:
            return
        tag = data[at + len(opening):gt]
        if tag[:1] not in (b" ", b"\t", b"\n", b"\r", b"/", b""):
            at = data.find(opening, gt, end)  # a longer name
            continue
        if tag.endswith(b"/"):
            yield tag[:-1], gt + 1, gt + 1
            at = data.find(opening, gt, end)
            continue
        close = data.find(closing, gt, end)
        if close < 0:
            return
        yield tag, gt + 1, close
        at = data.find(opening, close, end)


class _Window:
    """data[start:] as slices are taken, without copying the rest of a mapped file."""

    def __init__(self, data, start):
        self.data, self.start = data, start

    def __getitem__(self, part):
        return self.data[self.start + (part.start or 0):self.start + part.stop]


def _xml_values(at, text, dtype, header, compressor, data, appended, raw_appended):
    """One integer DataArray's values as int64, or None where it cannot be decoded here."""
    import base64
    import lzma
    import zlib

    import numpy as np

    fmt = at.get(b"format")
    values = None
    try:
        if fmt == b"ascii":
            values = np.array(text.split(), dtype=np.int64)
        elif compressor is not False and (fmt == b"binary" or (fmt == b"appended" and appended)):
            if fmt == b"binary":
                payload = _base64_payload(b"".join(text.split()), header, compressor)
            else:
                start = appended.end() + int(at.get(b"offset", b"0"))
                if raw_appended:
                    payload = _blocks(lambda s, n: data[start + s:start + s + n], header, compressor)
                else:
                    payload = _base64_payload(_Window(data, start), header, compressor)
            values = np.frombuffer(payload[:len(payload) // dtype.itemsize * dtype.itemsize], dtype)
            values = values.astype(np.int64)
    except (ValueError, TypeError, IndexError, zlib.error, lzma.LZMAError, base64.binascii.Error):
        values = None
    return values


def _memory_bytes():
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError):
        return 1 << 62


def _check_vtu_file(path):
    """What VTK 9.2's .vtu reader would crash on instead of reporting it: sizes it cannot
    allocate (it aborts), and a polyhedron face stream whose counts run past the face
    offsets (it reads and writes past its arrays before it says they don't match).
    Raises UserError; other problems are left to the reader, which reports them."""
    memory = _memory_bytes()
    for attributes, arrays in _xml_int_arrays(path, ("offsets", "faces", "faceoffsets")):
        try:
            points, cells = int(attributes.get(b"NumberOfPoints")), int(attributes.get(b"NumberOfCells"))
        except (TypeError, ValueError):
            continue
        offsets = arrays.get("offsets")
        connectivity = int(offsets[cells - 1]) if offsets is not None and 0 < cells <= len(offsets) else 0
        # Points as doubles; offsets, types and connectivity as 64-bit ids.
        need = 24 * points + 17 * cells + 8 * max(connectivity, 0)
        if need > memory:
            raise UserError("cannot read '%s': it declares %d points, %d cells and %d connectivity entries "
                            "(%.0f GiB), more than this machine's memory (%.0f GiB)"
                            % (path, points, cells, connectivity, need / 2.0 ** 30, memory / 2.0 ** 30))
        if arrays.get("faces") is not None and arrays.get("faceoffsets") is not None:
            _check_face_stream(path, arrays["faces"], arrays["faceoffsets"], cells)


def _check_face_stream(path, faces, ends, cells):
    """VTK's XML face stream: faceoffsets[c] is -1 or the end of cell c's record in faces,
    which holds its face count, then each face's size and point ids."""
    import numpy as np

    if len(ends) < cells:
        return  # the reader reports a short array
    ends = ends[:cells]
    poly = np.flatnonzero(ends >= 0)
    if not len(poly):
        return
    record_ends = ends[poly]
    total = int(record_ends.max())
    if len(faces) < total:
        return  # the reader reports a short array

    def broken(k):
        raise UserError("cannot read '%s': the face stream of polyhedron cell %d disagrees with its face offsets"
                        % (path, int(poly[k])))

    starts = np.concatenate(([0], record_ends[:-1]))
    bad = np.flatnonzero(starts >= record_ends)
    if len(bad):
        broken(bad[0])
    # Walk every record at once, one face per step, within each record's bounds.
    nfaces = faces[starts]
    at = starts + 1
    for f in range(int(min(nfaces.max(), total))):
        live = np.flatnonzero(nfaces > f)
        over = live[at[live] >= record_ends[live]]
        if len(over):
            broken(over[0])
        at[live] += faces[at[live]] + 1
    bad = np.flatnonzero((nfaces < 1) | (at != record_ends))
    if len(bad):
        broken(bad[0])


def _xml_files(path):
    """The .vtu files a .vtu, .pvtu or .vtm reads (nested .vtm included)."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".vtu":
        return [path]
    if ext not in (".pvtu", ".vtm"):
        return []
    import xml.etree.ElementTree as ET

    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError):
        return []  # the reader's own error
    files = []
    for e in root.iter():
        name = e.get("Source") if e.tag == "Piece" else (e.get("file") if e.tag == "DataSet" else None)
        piece = os.path.join(os.path.dirname(path), name) if name else None
        if piece and os.path.isfile(piece) and os.path.abspath(piece) != os.path.abspath(path):
            files.extend(_xml_files(piece))
    return files


def check_grid(grid):
    """The mesh checks of Filters/Core/hvMeshCheck.h (the backends run those on every
    grid) that VTK's filters need before the command line's info and bench run them:
    cells inside the points, finite coordinates, arrays as long as the points and
    cells. Polyhedron face streams are left to the readers and the backends. Raises
    UserError("invalid mesh: ...") with the backends' words."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    def invalid(text):
        raise UserError("invalid mesh: " + text)

    n_points, n_cells = grid.GetNumberOfPoints(), grid.GetNumberOfCells()
    cells = grid.GetCells()
    if n_cells and cells is not None:
        if not cells.IsValid():
            invalid("the cell offsets do not span the connectivity array")
        conn = vtk_to_numpy(cells.GetConnectivityArray())
        bad = np.flatnonzero((conn < 0) | (conn >= n_points))
        if len(bad):
            offsets = vtk_to_numpy(cells.GetOffsetsArray())
            cell = int(np.searchsorted(offsets, bad[0], side="right")) - 1
            pid = int(conn[bad[0]])
            invalid("cell %d refers to point %d%s" % (cell, pid, ", past the %d points" % n_points if pid >= 0 else ""))
    if n_points:
        x = vtk_to_numpy(grid.GetPoints().GetData()).reshape(-1, 3).astype(float)
        with np.errstate(invalid="ignore"):
            bad = np.flatnonzero((~np.isfinite(x) | (np.abs(x) > MAX_COORDINATE)).any(axis=1))
        if len(bad):
            row = x[bad[0]]
            v = row[(~np.isfinite(row)) | (np.abs(row) > MAX_COORDINATE)][0]
            invalid("point %d has the coordinate %s%s" % (bad[0], _cxx_number(v), "" if not np.isfinite(v)
                                                         else " (beyond +-1e18: rescale the mesh)"))
        if n_cells and (x.min(axis=0) == x.max(axis=0)).all():
            invalid("all %d points are at one position (zero extent)" % n_points)
    for label, data, need in (("point", grid.GetPointData(), n_points), ("cell", grid.GetCellData(), n_cells)):
        for i in range(data.GetNumberOfArrays()):
            a = data.GetArray(i)
            if a is not None and a.GetNumberOfTuples() < need:
                invalid("%s array '%s' has %d values for %d %ss" % (label, a.GetName(), a.GetNumberOfTuples(), need,
                                                                   label))


# Filters/Core/hvMeshCheck.h's MaxCoordinate (the core is not wrapped).
MAX_COORDINATE = 1e18


def _cxx_number(v):
    """A double as C++'s ostream writes it (nan, inf, 1e+30), so both checks read alike."""
    import math

    if math.isnan(v):
        return "nan" if math.copysign(1, v) > 0 else "-nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return "%g" % v


def _reader_errors():
    """Errors VTK reports through the output window while reading: those of the piece
    readers inside .pvtu and .vtm readers, whose events no one else sees."""
    from vtkmodules.vtkCommonCore import vtkOutputWindow

    window = vtkOutputWindow.GetInstance()
    collected = []

    def on_error(obj, event, calldata=None):
        collected.append(calldata or "error")

    on_error.CallDataType = "string0"
    tag = window.AddObserver("ErrorEvent", on_error)
    return window, tag, collected


def _collection_steps(path):
    """[(time, [files])] of a ParaView collection (.pvd: DataSet elements with a
    timestep and a file; parts of one timestep are read together) or a file series
    (.series, e.g. .vtm.series: JSON {"files": [{"name", "time"}]}), in time order."""
    import json
    import xml.etree.ElementTree as ET

    folder = os.path.dirname(path)
    steps = {}
    try:
        if path.lower().endswith(".pvd"):
            for e in ET.parse(path).getroot().iter("DataSet"):
                steps.setdefault(float(e.get("timestep", "0")), []).append(os.path.join(folder, e.get("file")))
        else:
            with open(path) as f:
                series = json.load(f)
            for e in series["files"]:
                steps.setdefault(float(e["time"]), []).append(os.path.join(folder, e["name"]))
    except (ET.ParseError, OSError, ValueError, KeyError, TypeError) as e:
        raise UserError("cannot read '%s': not a %s (%s)" % (
            path, "ParaView collection" if path.lower().endswith(".pvd") else "file series", first_line(e)))
    if not steps:
        raise UserError("cannot read '%s': it lists no data sets" % path)
    return sorted(steps.items())


def _is_collection(path):
    return os.path.splitext(path)[1].lower() in (".pvd", ".series")


class MeshSeries:
    """The time steps of a mesh file, an OpenFOAM case or a time series (.pvd,
    .vtm.series), each read as one checked vtkUnstructuredGrid. One reader serves every
    step of a file or case (vtkOpenFOAMReader keeps the mesh between steps)."""

    def __init__(self, path, cell_data=False, progress=None):
        if not os.path.exists(path):
            raise UserError("cannot read '%s': no such file" % path)
        self.path, self.cell_data, self.progress = path, cell_data, progress
        self.reader = None
        # OpenFOAM fields the reader failed on, left out: {(time, field): its message}.
        self.unreadable = {}
        self._reported = set()
        if _is_collection(path):
            self.files = _collection_steps(path)
            self.steps = [t for t, _ in self.files]
        else:
            self.files = None
            for piece in _xml_files(path):
                _check_vtu_file(piece)
            self.reader = self._reader(path)
            self.steps = self._run(self.reader, path, lambda: time_steps(self.reader))

    def _reader(self, path):
        reader = _make_reader(path, self.cell_data)
        if self.progress:
            reader.AddObserver("ProgressEvent", self.progress)
        return reader

    @staticmethod
    def _run(reader, path, action):
        """action() with the reader's errors (and those of the readers inside it, which
        reach only the output window) as one UserError."""
        errors = ErrorCollector()
        errors.watch(reader)
        window, tag, window_errors = _reader_errors()
        try:
            result = action()
        finally:
            window.RemoveObserver(tag)
        if errors.errors or window_errors:
            raise UserError("cannot read '%s': %s" % (path, first_line((errors.errors or window_errors)[0])))
        return result

    def step_at(self, time):
        """The written time a --time value picks: the step at or before it. Before the
        first step, or after the last, is an error (no step covers it)."""
        steps = self.steps
        if not steps:
            raise UserError("'%s' has no time steps; drop --time" % self.path)
        # Written times are decimal (0.1 in a folder name): a value within a relative
        # 1e-9 of a step is that step.
        tolerance = 1e-9 * max(1.0, abs(steps[-1]), abs(steps[0]))
        if time < steps[0] - tolerance or time > steps[-1] + tolerance:
            raise UserError("time %g is outside the time steps of '%s' [%g, %g]"
                            % (time, self.path, steps[0], steps[-1]))
        return max(t for t in steps if t <= time + tolerance)

    def select(self, spec):
        """The steps a --time option names: None (the first step, or the static mesh),
        a number (step_at), "all", or "A:B" (every written time in [A, B], either end
        may be left out)."""
        if spec is None:
            return [self.steps[0]] if self.steps else [None]
        if isinstance(spec, (int, float)):
            return [self.step_at(spec)]
        if not self.steps:
            raise UserError("'%s' has no time steps; drop --time" % self.path)
        if spec == "all":
            return list(self.steps)
        lo, hi = spec
        lo = self.steps[0] if lo is None else lo
        hi = self.steps[-1] if hi is None else hi
        tolerance = 1e-9 * max(1.0, abs(self.steps[-1]), abs(self.steps[0]))
        chosen = [t for t in self.steps if lo - tolerance <= t <= hi + tolerance]
        if not chosen:
            raise UserError("no time step of '%s' in %s:%s (steps: %s)"
                            % (self.path, "" if spec[0] is None else "%g" % lo, "" if spec[1] is None else "%g" % hi,
                               ", ".join("%g" % t for t in self.steps)))
        return chosen

    def read(self, time=None):
        """The grid at written time `time` (a value of self.steps; None: the reader's
        default, the first step)."""
        if self.files is not None:
            files = dict(self.files)[self.steps[0] if time is None else time]
            grids = []
            for f in files:
                if not os.path.exists(f):
                    raise UserError("cannot read '%s': it lists '%s', which does not exist" % (self.path, f))
                for piece in _xml_files(f):
                    _check_vtu_file(piece)
                reader = self._reader(f)
                self._run(reader, f, reader.Update)
                grids.append(_to_unstructured(reader.GetOutputDataObject(0)))
            grid = grids[0] if len(grids) == 1 else _to_unstructured(_multiblock(grids))
            label = files[0]
        else:
            reader = self.reader
            if reader.IsA("vtkOpenFOAMReader"):
                self._read_foam_step(time)
            else:
                self._run(reader, self.path, reader.Update if time is None else lambda: reader.UpdateTimeStep(time))
            grid = _internal_mesh(reader)
            label = self.path
        if grid.GetNumberOfCells() == 0 and grid.GetNumberOfPoints() == 0:
            raise UserError("cannot read '%s': no cells (not a mesh, or an unreadable file)" % label)
        if self.cell_data:
            # Cell values alone (an OpenFOAM reader made no point data then).
            grid.GetPointData().Initialize()
        check_grid(grid)
        return grid


    def new_unreadable(self):
        """[(time, field, message)] of the fields left out since the last call."""
        new = [(t, f, m) for (t, f), m in self.unreadable.items() if (t, f) not in self._reported]
        self._reported.update((t, f) for t, f, _ in new)
        return new

    def _read_foam_step(self, time):
        """Reads an OpenFOAM step; a field file the reader fails on (it stops at the
        first one: a `$macro` or an `#includeEtc` it does not expand, a truncated list)
        is left out of that step with a warning in self.unreadable, so that the other
        fields still render. A failure that names no field (the mesh) is the error."""
        reader = self.reader
        fields = {}
        for kind in ("Cell", "Point"):
            for i in range(getattr(reader, "GetNumberOf%sArrays" % kind)()):
                name = getattr(reader, "Get%sArrayName" % kind)(i)
                fields[name] = kind
                getattr(reader, "Set%sArrayStatus" % kind)(name, 1)  # left out at another step, maybe
        update = reader.Update if time is None else lambda: reader.UpdateTimeStep(time)
        for _ in range(len(fields) + 1):
            try:
                return self._run(reader, self.path, update)
            except UserError as e:
                m = re.search(r" of (\S+): ", str(e))
                field = os.path.basename(m.group(1)) if m else None
                field = field[:-3] if field and field.endswith(".gz") else field
                if m is None or field not in fields or os.path.basename(os.path.dirname(m.group(1))) == "polyMesh":
                    raise
                getattr(reader, "Set%sArrayStatus" % fields.pop(field))(field, 0)
                self.unreadable[(time, field)] = str(e).split(": ", 1)[-1]


def _multiblock(grids):
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

    m = vtkMultiBlockDataSet()
    for i, g in enumerate(grids):
        m.SetBlock(i, g)
    return m


def _internal_mesh(reader):
    """An OpenFOAM reader's internal mesh (its block 0, "internalMesh"; patches and
    zones are further blocks, which would count cells twice); any other reader's
    output as one grid."""
    data = reader.GetOutputDataObject(0)
    if reader.IsA("vtkOpenFOAMReader") and isinstance(data, vtkCompositeDataSet):
        for i in range(data.GetNumberOfBlocks()):
            meta = data.GetMetaData(i) if data.HasMetaData(i) else None
            if meta is not None and meta.Get(data.NAME()) == "internalMesh":
                block = data.GetBlock(i)
                # Our own grid sharing the reader's arrays: the reader's output changes
                # at its next step, this one does not.
                grid = vtkUnstructuredGrid()
                if block is not None:
                    grid.ShallowCopy(block)
                return grid
    return _to_unstructured(data)


def read_mesh(path, time=None, progress=None, cell_data=False):
    """Reads `path` into a vtkUnstructuredGrid, at time `time` (nearest step at or
    before it) when given. Returns (grid, time steps). Raises UserError, also for a
    grid that fails check_grid. cell_data: cell arrays only (OpenFOAM: without the
    reader's interpolation to the points)."""
    series = MeshSeries(path, cell_data, progress)
    return series.read(series.select(time)[0]), series.steps


def same_cells(a, b):
    """Whether grids a and b have the same cells (types, connectivity, polyhedron
    faces), by identity or by value."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if a.GetNumberOfCells() != b.GetNumberOfCells() or a.GetNumberOfPoints() != b.GetNumberOfPoints():
        return False
    if a.GetCells() is b.GetCells() and a.GetCellTypesArray() is b.GetCellTypesArray() and a.GetFaces() is b.GetFaces():
        return True

    def arrays(g):
        c = g.GetCells()
        return [c.GetOffsetsArray() if c else None, c.GetConnectivityArray() if c else None, g.GetCellTypesArray(),
                g.GetFaces(), g.GetFaceLocations()]

    for x, y in zip(arrays(a), arrays(b)):
        if (x is None) != (y is None):
            return False
        if x is not None and x is not y and not np.array_equal(vtk_to_numpy(x), vtk_to_numpy(y)):
            return False
    return True


def same_points(a, b):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if a.GetPoints() is b.GetPoints():
        return True
    if a.GetPoints() is None or b.GetPoints() is None:
        return False
    return np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData()))


def update_step(current, new):
    """Moves the time step `new` into the grid `current` where the mesh allows, so that
    a mapper rendering `current` keeps what does not change. Returns (grid to render,
    what changed): "fields" (same points and cells: the arrays are swapped, the
    mapper keeps its bricks), "points" (same cells, moved points: the mapper
    partitions again) or "mesh" (other cells: `new` itself)."""
    if not same_cells(current, new):
        return new, "mesh"
    change = "fields"
    if not same_points(current, new):
        current.SetPoints(new.GetPoints())
        change = "points"
    current.GetPointData().ShallowCopy(new.GetPointData())
    current.GetCellData().ShallowCopy(new.GetCellData())
    return current, change


def _foam_field_class(path):
    """The FoamFile class of a field file (volScalarField, ...), or None."""
    import gzip

    try:
        opener = gzip.open if path.endswith(".gz") else open
        with opener(path, "rb") as f:
            head = f.read(2048)
    except OSError:
        return None
    m = re.search(rb"\bclass\s+(\w+)\s*;", head)
    return m.group(1).decode() if m and head.lstrip().startswith((b"FoamFile", b"/*")) else None


def openfoam_disk_fields(series, time):
    """The volume fields written in the time folder of `time` (by their files), for
    telling a field the reader dropped, or one not written at that time."""
    reader = series.reader
    names = reader.GetTimeNames()
    values = reader.GetTimeValues()
    folder = None
    for i in range(names.GetNumberOfValues() if names else 0):
        if abs(values.GetValue(i) - time) <= 1e-9 * max(1.0, abs(time)):
            folder = os.path.join(openfoam_case_dir(series.path), names.GetValue(i))
    if folder is None or not os.path.isdir(folder):
        return []
    fields = []
    for f in sorted(os.listdir(folder)):
        cls = _foam_field_class(os.path.join(folder, f))
        if cls and cls.startswith("vol") and cls.endswith("Field"):
            fields.append(f[:-3] if f.endswith(".gz") else f)
    return fields


def openfoam_structure(path):
    """(patches, zones) of a case as vtkOpenFOAMReader reads them at its first time:
    [(patch name, faces)] and [(zone kind/name, cells or faces or points)]."""
    from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader

    _check_openfoam_case(path)
    r = vtkOpenFOAMReader()
    r.SetFileName(os.path.join(path, "system", "controlDict") if os.path.isdir(path) else path)
    r.DecomposePolyhedraOff()
    r.CreateCellToPointOff()
    r.ReadZonesOn()
    r.UpdateInformation()
    for i in range(r.GetNumberOfPatchArrays()):
        name = r.GetPatchArrayName(i)
        r.SetPatchArrayStatus(name, 1 if name.startswith("patch/") else 0)
    # Fields play no part in the structure.
    for i in range(r.GetNumberOfCellArrays()):
        r.SetCellArrayStatus(r.GetCellArrayName(i), 0)
    MeshSeries._run(r, path, r.Update)
    patches, zones = [], []

    def walk(data, trail):
        for i in range(data.GetNumberOfBlocks()):
            block = data.GetBlock(i)
            name = data.GetMetaData(i).Get(data.NAME()) if data.HasMetaData(i) else str(i)
            if block is None:
                continue
            if block.IsA("vtkMultiBlockDataSet"):
                walk(block, trail + [name])
            elif trail[:1] == ["boundary"]:
                patches.append((name, block.GetNumberOfCells()))
            elif trail[:1] == ["zones"]:
                # cellZones: cells; faceZones: faces (polygons); pointZones: vertices.
                zones.append(("/".join(trail[1:] + [name]), block.GetNumberOfCells()))

    walk(r.GetOutput(), [])
    return patches, zones
