# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Reading meshes: whatever VTK's readers of this build handle, as one
vtkUnstructuredGrid, at a chosen time step."""

import os
import re

from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkUnstructuredGrid, vtkDataSet
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

from .errors import UserError, ErrorCollector, first_line


def _make_reader(path):
    """The VTK reader for a path (file or OpenFOAM case directory)."""
    ext = os.path.splitext(path)[1].lower()
    if os.path.isdir(path) or ext == ".foam" or os.path.basename(path) == "controlDict":
        from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader

        case = path
        if os.path.isdir(path):
            # vtkOpenFOAMReader wants a file inside the case: controlDict serves.
            case = os.path.join(path, "system", "controlDict")
            if not os.path.isfile(case):
                raise UserError("cannot read '%s': a directory that is not an OpenFOAM case" % path)
        r = vtkOpenFOAMReader()
        r.SetFileName(case)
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
                        "Exodus .e/.ex2/.exo, OpenFOAM case)" % (path, ext or "(none)"))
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


def read_mesh(path, time=None, progress=None):
    """Reads `path` into a vtkUnstructuredGrid, at time `time` (nearest step at or
    before it) when given. Returns (grid, time steps). Raises UserError, also for a
    grid that fails check_grid."""
    if not os.path.exists(path):
        raise UserError("cannot read '%s': no such file" % path)
    for piece in _xml_files(path):
        _check_vtu_file(piece)
    reader = _make_reader(path)
    errors = ErrorCollector()
    errors.watch(reader)
    if progress:
        reader.AddObserver("ProgressEvent", progress)
    window, tag, window_errors = _reader_errors()
    try:
        steps = time_steps(reader)
        if time is not None:
            if not steps:
                raise UserError("'%s' has no time steps; drop --time" % path)
            if time < steps[0] or time > steps[-1]:
                raise UserError("time %g is outside the time steps of '%s' [%g, %g]"
                                % (time, path, steps[0], steps[-1]))
            reader.UpdateTimeStep(time)
        else:
            reader.Update()
    finally:
        window.RemoveObserver(tag)
    if errors.errors or window_errors:
        raise UserError("cannot read '%s': %s" % (path, first_line((errors.errors or window_errors)[0])))
    grid = _to_unstructured(reader.GetOutputDataObject(0))
    if grid.GetNumberOfCells() == 0 and grid.GetNumberOfPoints() == 0:
        raise UserError("cannot read '%s': no cells (not a mesh, or an unreadable file)" % path)
    check_grid(grid)
    return grid, steps
