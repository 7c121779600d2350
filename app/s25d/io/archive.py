"""Reading and writing .s25d files: a zip of mimetype, document.json, assets/ and a thumbnail.

Loading trusts nothing in the file (see zip_safe, json_strict and document_json): every
fault raises S25DFormatError as one line ``file: entry: json.path: problem``. Nothing is
executed and nothing is written while loading. Saving is atomic: the archive is written
to a temporary file in the target folder, flushed to disk with fsync and moved over the
old file with os.replace, so a failed save leaves the previous file byte for byte.
docs/FORMAT.md is the specification.
"""
from __future__ import annotations

import io
import os
import struct
import tempfile
import zipfile
from collections.abc import Callable
from importlib.abc import Traversable
from pathlib import Path

from s25d.errors import S25DError, S25DFormatError
from s25d.io import limits
from s25d.io.document_json import document_from_json, document_to_json
from s25d.io.json_strict import dump_json, format_path, parse_json
from s25d.io.zip_safe import STORED, ZipEntry, check_entry_name, read_central_directory, read_entry
from s25d.model.document import Document

MIMETYPE = b"application/x-s25d"
MIMETYPE_ENTRY = "mimetype"
DOCUMENT_ENTRY = "document.json"
THUMBNAIL_ENTRY = "thumbnail.png"
ASSET_PREFIX = "assets/"
RESERVED_ENTRIES = frozenset({MIMETYPE_ENTRY, DOCUMENT_ENTRY, THUMBNAIL_ENTRY})
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_ZIP_DATE = (1980, 1, 1, 0, 0, 0)

Thumbnailer = Callable[[Document], bytes]


def load_document(path: str | os.PathLike[str] | Traversable) -> Document:
    """The Document in a .s25d file; S25DFormatError naming the file and the fault.

    ``path`` may also be an importlib.resources Traversable (a sample inside the package).
    """
    source = str(path)
    try:
        if isinstance(path, (str, os.PathLike)):
            with open(path, "rb") as handle:
                blob = handle.read(limits.MAX_ARCHIVE_BYTES + 1)
        else:
            blob = path.read_bytes()
    except OSError as error:
        raise S25DFormatError(f"{source}: cannot read: {error.strerror or error}") from None
    return read_archive(blob, source)


def validate_file(path: str | os.PathLike[str] | Traversable) -> Document:
    """Check a .s25d file completely (as loading does); returns the Document when it is valid."""
    return load_document(path)


def read_archive(blob: bytes, source: str = "file") -> Document:
    """The Document in the bytes of a .s25d archive; ``source`` names it in messages."""
    entries = read_central_directory(blob, source)
    _check_mimetype(blob, entries, source)
    by_name = {entry.name: entry for entry in entries}
    if DOCUMENT_ENTRY not in by_name:
        raise S25DFormatError(f"{source}: {DOCUMENT_ENTRY}: missing")
    raw = read_entry(blob, by_name[DOCUMENT_ENTRY], source, limits.MAX_JSON_BYTES)
    doc = document_from_json(parse_json(raw, f"{source}: {DOCUMENT_ENTRY}"), source)
    total = 0
    for entry in entries:
        if entry.name in (MIMETYPE_ENTRY, DOCUMENT_ENTRY):
            continue
        if entry.is_directory:
            if entry.size:
                raise S25DFormatError(f"{source}: {entry.name}: a directory entry must be empty")
            continue
        content = read_entry(blob, entry, source)
        total += len(content)
        if total > limits.MAX_TOTAL_BYTES:
            raise S25DFormatError(f"{source}: uncompressed size over the limit of {limits.MAX_TOTAL_BYTES} bytes")
        if entry.name == THUMBNAIL_ENTRY:
            check_png(content, f"{source}: {entry.name}")
        elif entry.name.startswith(ASSET_PREFIX) and entry.name.lower().endswith(".png"):
            check_png(content, f"{source}: {entry.name}")
            doc.assets[entry.name] = content
        else:
            doc.unknown_assets[entry.name] = content
    check_asset_references(doc, f"{source}: {DOCUMENT_ENTRY}")
    return doc


def _check_mimetype(blob: bytes, entries: list[ZipEntry], source: str) -> None:
    first = entries[0] if entries else None
    if first is None or first.name != MIMETYPE_ENTRY:
        if any(entry.name == MIMETYPE_ENTRY for entry in entries):
            raise S25DFormatError(f"{source}: mimetype: must be the first entry of the archive")
        raise S25DFormatError(f"{source}: mimetype: missing (not an s25d file)")
    if first.header_offset != 0 or first.method != STORED or first.local_extra_length:
        raise S25DFormatError(f"{source}: mimetype: must be stored uncompressed at the start, without extra fields")
    content = read_entry(blob, first, source, len(MIMETYPE) + 64)
    if content != MIMETYPE:
        raise S25DFormatError(f"{source}: mimetype: is {content[:64]!r}, expected {MIMETYPE.decode()!r}")


def check_png(data: bytes, where: str) -> tuple[int, int]:
    """(width, height) of a PNG within the pixel caps, its chunks verified; else S25DFormatError.

    The size is read from the IHDR chunk before Pillow sees the data, so an image bomb
    is refused without decoding anything.
    """
    if not data.startswith(PNG_SIGNATURE):
        raise S25DFormatError(f"{where}: not a PNG image")
    if len(data) < 33 or data[12:16] != b"IHDR":
        raise S25DFormatError(f"{where}: corrupt PNG (no IHDR header)")
    width, height = struct.unpack(">II", data[16:24])
    if not (0 < width <= limits.MAX_IMAGE_SIDE and 0 < height <= limits.MAX_IMAGE_SIDE) \
            or width * height > limits.MAX_IMAGE_PIXELS:
        raise S25DFormatError(
            f"{where}: {width}x{height} pixels is over the limit ({limits.MAX_IMAGE_SIDE} per side, "
            f"{limits.MAX_IMAGE_PIXELS} in all)"
        )
    from PIL import Image

    try:
        with Image.open(io.BytesIO(data), formats=["PNG"]) as image:
            image.verify()
    except Exception as error:  # noqa: BLE001 - Pillow raises many types for damaged data
        raise S25DFormatError(f"{where}: corrupt PNG ({type(error).__name__}: {str(error)[:80]})") from None
    return width, height


def check_asset_references(doc: Document, where: str) -> None:
    """Every material parameter naming ``assets/...`` names an asset the archive holds."""
    for index, material in enumerate(doc.materials.values()):
        for name, value in material.params.items():
            if isinstance(value, str) and value.startswith(ASSET_PREFIX) \
                    and value not in doc.assets and value not in doc.unknown_assets:
                path = format_path(("materials", index, "params", name))
                raise S25DFormatError(f"{where}: {path}: names asset {value!r} that is not in the archive")


def write_archive(doc: Document, thumbnail: Thumbnailer | None = None, source: str = "file") -> bytes:
    """The bytes of a .s25d archive for ``doc``, checked as a reader would check them."""
    where = f"{source}: cannot save"
    data = document_to_json(doc)
    document_from_json(data, where)
    _check_entries_to_write(doc, where)
    check_asset_references(doc, f"{where}: {DOCUMENT_ENTRY}")
    thumbnail_png = thumbnail(doc) if thumbnail is not None else None
    if thumbnail_png is not None:
        if not isinstance(thumbnail_png, bytes):
            raise S25DError(f"{where}: {THUMBNAIL_ENTRY}: the thumbnail callable returned {type(thumbnail_png).__name__}, not PNG bytes")
        width, height = check_png(thumbnail_png, f"{where}: {THUMBNAIL_ENTRY}")
        if max(width, height) > limits.THUMBNAIL_SIZE:
            raise S25DError(f"{where}: {THUMBNAIL_ENTRY}: {width}x{height} is larger than {limits.THUMBNAIL_SIZE} px")
    document_bytes = dump_json(data)
    _check_sizes_to_write(doc, document_bytes, thumbnail_png, where)
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        _write_entry(archive, MIMETYPE_ENTRY, MIMETYPE, zipfile.ZIP_STORED)
        _write_entry(archive, DOCUMENT_ENTRY, document_bytes, zipfile.ZIP_DEFLATED)
        for name, content in doc.assets.items():
            _write_entry(archive, name, content, zipfile.ZIP_DEFLATED)
        for name, content in doc.unknown_assets.items():
            _write_entry(archive, name, content, zipfile.ZIP_DEFLATED)
        if thumbnail_png is not None:
            _write_entry(archive, THUMBNAIL_ENTRY, thumbnail_png, zipfile.ZIP_STORED)
    blob = buffer.getvalue()
    if len(blob) > limits.MAX_ARCHIVE_BYTES:
        raise S25DError(f"{where}: the archive would be {len(blob)} bytes, over the limit of {limits.MAX_ARCHIVE_BYTES}")
    return blob


def _check_entries_to_write(doc: Document, where: str) -> None:
    for name, content in doc.assets.items():
        check_entry_name(name, where)
        if not name.startswith(ASSET_PREFIX) or not name.lower().endswith(".png"):
            raise S25DError(f"{where}: asset {name!r}: asset names are assets/NAME.png")
        check_png(content, f"{where}: {name}")
    for name in doc.unknown_assets:
        check_entry_name(name, where)
        if name in RESERVED_ENTRIES or name in doc.assets or name.endswith("/"):
            raise S25DError(f"{where}: unknown entry {name!r} collides with a reserved or asset entry")
    count = 3 + len(doc.assets) + len(doc.unknown_assets)
    if count > limits.MAX_ENTRIES:
        raise S25DError(f"{where}: {count} entries is over the limit of {limits.MAX_ENTRIES}")


def _check_sizes_to_write(doc: Document, document_bytes: bytes, thumbnail_png: bytes | None, where: str) -> None:
    """The limits a reader applies, applied before writing, so that s25d never writes a file it would refuse."""
    if len(document_bytes) > limits.MAX_JSON_BYTES:
        raise S25DError(f"{where}: {DOCUMENT_ENTRY} would be {len(document_bytes)} bytes, over the limit of {limits.MAX_JSON_BYTES}")
    contents = {**doc.assets, **doc.unknown_assets}
    for name, content in contents.items():
        if len(content) > limits.MAX_ENTRY_BYTES:
            raise S25DError(f"{where}: {name}: {len(content)} bytes is over the limit of {limits.MAX_ENTRY_BYTES}")
    total = len(document_bytes) + sum(len(c) for c in contents.values()) + len(thumbnail_png or b"")
    if total > limits.MAX_TOTAL_BYTES:
        raise S25DError(f"{where}: {total} bytes in all is over the limit of {limits.MAX_TOTAL_BYTES}")


def _write_entry(archive: zipfile.ZipFile, name: str, content: bytes, method: int) -> None:
    info = zipfile.ZipInfo(name, date_time=_ZIP_DATE)
    info.compress_type = method
    info.create_system = 3
    info.external_attr = 0o100644 << 16
    archive.writestr(info, content)


def save_document(doc: Document, path: str | os.PathLike[str], thumbnail: Thumbnailer | None = None) -> None:
    """Write ``doc`` to ``path`` atomically; on failure the old file is untouched and S25DError says why.

    ``thumbnail`` is an optional callable ``doc -> PNG bytes`` (at most 256 px), given by
    callers that can render; it is called before the file system is touched.
    """
    target = Path(path)
    blob = write_archive(doc, thumbnail, str(path))
    write_atomically(target, blob)


def write_atomically(target: Path, blob: bytes) -> None:
    """Temporary file in the same folder, written, fsynced, then os.replace'd over ``target``.

    A symbolic link is followed, so the file it points to is replaced, not the link. The
    temporary file's name carries this process's id (``.NAME.PID.XXXX.tmp``), so that one left
    by a process that was killed mid-save is recognised and removed (``remove_stale_temporaries``).
    """
    if target.is_symlink():
        target = Path(os.path.realpath(target))
    folder = target.parent
    try:
        mode = os.stat(target).st_mode & 0o7777
    except OSError:
        mode = 0o644
    remove_stale_temporaries(target)
    temp_name = ""
    try:
        handle, temp_name = tempfile.mkstemp(prefix=f".{target.name}.{os.getpid()}.", suffix=".tmp", dir=folder)
        try:
            _write_all(handle, blob)
            os.fsync(handle)
        finally:
            os.close(handle)
        os.chmod(temp_name, mode)
        os.replace(temp_name, target)
        temp_name = ""
        _fsync_folder(folder)
    except OSError as error:
        raise S25DError(f"{target}: cannot save: {error.strerror or error}") from None
    finally:
        if temp_name:
            _remove_quietly(temp_name)


def _write_all(handle: int, blob: bytes) -> None:
    view = memoryview(blob)
    while view:
        written = os.write(handle, view)
        if written <= 0:
            raise OSError(28, "No space left on device")
        view = view[written:]


def _fsync_folder(folder: Path) -> None:
    """Make the rename itself durable (POSIX); folders cannot be opened on some systems."""
    try:
        handle = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(handle)
    except OSError:
        pass
    finally:
        os.close(handle)


def remove_stale_temporaries(target: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files that saves of ``target`` left beside it when their process
    died (killed, crashed, power cut) before moving them over it; the ones of live processes,
    still being written, stay. Returns what was removed."""
    target = Path(target)
    removed = []
    try:
        candidates = list(target.parent.glob(f".{glob_escape(target.name)}.*.tmp"))
    except OSError:
        return []
    for candidate in candidates:
        pid = candidate.name[len(target.name) + 2:].split(".", 1)[0]
        if pid.isdigit() and not _process_alive(int(pid)):
            _remove_quietly(str(candidate))
            removed.append(candidate)
    return removed


def glob_escape(name: str) -> str:
    """``name`` with glob's special characters taken literally."""
    return "".join(f"[{c}]" if c in "*?[" else c for c in name)


def _process_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True  # it exists, owned by someone else
    return True


def _remove_quietly(name: str) -> None:
    try:
        os.unlink(name)
    except OSError:
        pass
