"""Record a run to MCAP, and read recordings back, including killed and damaged ones.

A recording holds one channel per topic of the recording table in ``DESIGN.md``, and the channels
Foxglove's own panels draw (``/tf``, ``/scene``, ``/log``, ``/robot_description``, with Foxglove's
well-known schemas, see :mod:`executive.foxglove_schemas`): JSON messages (``json`` message
encoding) described by a JSON Schema (``jsonschema`` schema encoding), which is what Foxglove
expects of JSON data.

Log time is the wall-clock *epoch* of the run plus *sim* time, in nanoseconds: the recording
replays on the timeline the tree saw, however fast the simulation ran, and Foxglove's timeline
shows the date it ran. The epoch is fixed by the first message (the wall clock then, less that
message's sim time) and kept in a ``saytree`` metadata record (``epoch_ns``, ``sim_start``) and in
every channel's metadata (``epoch_ns``); :func:`read_messages` subtracts it again, so readers see
sim seconds. A recording without an epoch (written before there was one) reads as before.

Layout: the header, then each topic's schema and channel records (outside the chunks, so a
damaged chunk cannot take a channel with it), then zstd-compressed chunks, each followed by its
message indexes. The recorder closes the open chunk as soon as it spans ``flush_period`` of log
time, and every time it writes one it also ends the file with a data-end record, a footer with no
summary and the closing magic, which the next chunk overwrites. A process killed with SIGKILL
between two chunks therefore leaves a valid MCAP file that stock readers read linearly, short of
the open chunk (at most ``flush_period`` [sim s]); :meth:`Recorder.close` writes the summary
(schemas, channels, statistics, chunk indexes) that makes the file indexed.

Reading (:func:`read_messages`, :func:`recover`) walks the records one by one: a file that ends
inside a record (killed while writing a chunk) is read up to its last complete record, and a chunk
that fails its checks is skipped and reported as :class:`RecordingDamage`. :func:`recover` writes
an indexed copy of whatever can be read.
"""

from __future__ import annotations

import io
import json
import math
import os
import struct
import time
import warnings
import zlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from types import TracebackType
from typing import IO, Any, NamedTuple, Self

import zstandard
from mcap.data_stream import ReadDataStream, RecordBuilder
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.records import (
    Attachment,
    AttachmentIndex,
    Channel,
    Chunk,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    McapRecord,
    Message,
    MessageIndex,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)
from mcap.stream_reader import breakup_chunk
from mcap.well_known import MessageEncoding, SchemaEncoding

from executive.errors import SaytreeError, UsageError
from executive.foxglove_schemas import FOXGLOVE_TOPICS
from primitives.actions import GUARD_VERDICTS

_NULLABLE_STRING: dict[str, Any] = {"type": ["string", "null"]}
_NUMBER_ARRAY: dict[str, Any] = {"type": "array", "items": {"type": "number"}}


def _object(properties: dict[str, Any], required: list[str], **extra: Any) -> dict[str, Any]:
    """Return a JSON Schema object type (extra keys allowed: the contracts may grow)."""
    return {"type": "object", "properties": properties, "required": required, **extra}


_STEP = _object({"action": {"type": "string"}}, ["action"], description="One ParseResult step.")

_TREE_NODE = _object(
    {
        "id": {"type": "string", "description": "Position path from the root: '0', '0/2', '0/2/1'."},
        "name": {"type": "string"},
        "type": {"type": "string", "description": "Class name of the behaviour."},
        "status": {"type": "string", "enum": ["INVALID", "RUNNING", "SUCCESS", "FAILURE"]},
        "parent": {"type": ["string", "null"]},
        "kind": {
            "type": "string",
            "enum": ["sequence", "selector", "parallel", "decorator", "composite", "leaf"],
        },
        "memory": {"type": "boolean", "description": "Sequences and selectors only."},
        "params": {"type": "object", "description": "A leaf's or guard's parameters()."},
        "feedback": {"type": "string"},
    },
    ["id", "name", "type", "status", "parent"],
)

TOPICS: dict[str, dict[str, Any]] = {
    "/language/command": _object(
        {
            "id": {"type": "string", "description": "Command id, e.g. cmd-3."},
            "text": {"type": "string"},
            "source": {"type": "string", "description": "Where it came from: repl, mission, api, voice..."},
            "hypothesis": {
                "type": "object",
                "description": "voice only: what the recogniser heard (text, confidence, words with scores).",
            },
            "confidence": {"type": "number", "description": "voice only: the hypothesis' confidence, 0..1."},
            "audio": {"type": "object", "description": "voice only: where the utterance is on /audio."},
        },
        ["id", "text", "source"],
        title="saytree.LanguageCommand",
    ),
    "/language/parse": _object(
        {
            "id": {"type": "string"},
            "text": {"type": "string"},
            "status": {"type": "string", "enum": ["ok", "clarify", "rejected", "unsupported"]},
            "reason": _NULLABLE_STRING,
            "steps": {"type": "array", "items": _STEP},
            "candidates": {
                "type": ["object", "null"],
                "additionalProperties": {"type": "array", "items": {"type": "string"}},
            },
        },
        ["id", "text", "status", "reason", "steps", "candidates"],
        title="saytree.LanguageParse",
    ),
    "/language/action_status": _object(
        {
            "id": {"type": "string"},
            "status": {
                "type": "string",
                "description": "queued, executing, succeeded, failed, rejected, stopped, paused, clarify...",
            },
            "message": {"type": "string"},
            "step": {
                "type": ["integer", "object", "null"],
                "description": "The step being executed (index or step), if any.",
            },
        },
        ["id", "status", "message", "step"],
        title="saytree.ActionStatus",
    ),
    "/tree/snapshot": _object(
        {"tick": {"type": "integer"}, "nodes": {"type": "array", "items": _TREE_NODE}},
        ["tick", "nodes"],
        title="saytree.TreeSnapshot",
    ),
    "/joint_states": _object(
        {
            "name": {"type": "array", "items": {"type": "string"}},
            "position": {**_NUMBER_ARRAY, "description": "[rad] or [m]"},
            "velocity": {**_NUMBER_ARRAY, "description": "[rad/s] or [m/s]"},
        },
        ["name", "position", "velocity"],
        title="saytree.JointStates",
    ),
    "/robot/base": _object(
        {
            "x": {"type": "number", "description": "[m], world frame"},
            "y": {"type": "number", "description": "[m], world frame"},
            "yaw": {"type": "number", "description": "[rad]"},
            "vx": {"type": "number", "description": "[m/s]"},
            "vy": {"type": "number", "description": "[m/s]"},
            "vyaw": {"type": "number", "description": "[rad/s]"},
        },
        ["x", "y", "yaw", "vx", "vy", "vyaw"],
        title="saytree.RobotBase",
    ),
    "/world/objects": _object(
        {
            "objects": {
                "type": "array",
                "items": _object(
                    {
                        "id": {"type": "string"},
                        "position": {**_NUMBER_ARRAY, "description": "[m], world frame"},
                        "held_by": _NULLABLE_STRING,
                    },
                    ["id", "position", "held_by"],
                ),
            }
        },
        ["objects"],
        title="saytree.WorldObjects",
    ),
    "/safety/event": _object(
        {
            "guard": {"type": "string"},
            "verdict": {"type": "string", "enum": list(GUARD_VERDICTS)},
            "message": {"type": "string"},
        },
        ["guard", "verdict", "message"],
        title="saytree.SafetyEvent",
    ),
    "/speech": _object(
        {"text": {"type": "string"}, "to": _NULLABLE_STRING},
        ["text", "to"],
        title="saytree.Speech",
    ),
}
"""Topic -> JSON Schema of its messages: the recording table of ``DESIGN.md``."""

AUDIO_TOPICS: dict[str, dict[str, Any]] = {
    "/audio": _object(
        {
            "timestamp": {
                "type": "object",
                "properties": {
                    "sec": {"type": "integer", "minimum": 0},
                    "nsec": {"type": "integer", "minimum": 0},
                },
                "required": ["sec", "nsec"],
                "description": "Start of the block (the run's epoch + sim time).",
            },
            "data": {"type": "string", "contentEncoding": "base64", "description": "Interleaved samples."},
            "format": {"type": "string", "description": "pcm-s16: signed 16-bit little-endian PCM."},
            "sample_rate": {"type": "integer", "minimum": 1, "description": "[Hz]"},
            "number_of_channels": {"type": "integer", "minimum": 1},
        },
        ["timestamp", "data", "format", "sample_rate", "number_of_channels"],
        title="foxglove.RawAudio",
        description="A spoken command's audio, as the recogniser heard it (Foxglove's RawAudio).",
    ),
}
"""Topic -> JSON Schema of the spoken commands' audio (:mod:`executive.voice`)."""

RECORDED_TOPICS: dict[str, dict[str, Any]] = {**TOPICS, **FOXGLOVE_TOPICS, **AUDIO_TOPICS}
JOINT_RATE_TOPICS = ("/joint_states", "/robot/base", "/tf")
"""The topics that come every tick, which ``joint_rate`` decimates (see :meth:`Recorder.decimated`)."""
_RATE_SLACK = 1e-6  # [s] a message this early for its period is on time (sim times accumulate rounding)
"""Every topic a :class:`Recorder` takes by default: :data:`TOPICS`, the Foxglove channels, the audio."""

EPOCH_METADATA = "saytree"
"""Name of the metadata record that holds the run's epoch (``epoch_ns``) and ``sim_start`` [s]."""


class RecordingError(SaytreeError):
    """A recording cannot be created, or a file is not a readable recording.

    Attributes:
        path: The file.
        problem: What is wrong.
    """

    def __init__(self, path: str | Path, problem: str) -> None:
        self.path = str(path)
        self.problem = problem
        super().__init__(f"{path}: {problem}")


class RecordedMessage(NamedTuple):
    """One message read back from a recording."""

    topic: str
    message: dict[str, Any]
    log_time: float  # [sim s] (the recording's epoch subtracted)


def json_default(value: Any) -> Any:
    """Encode the values ``json`` does not know: numpy arrays and scalars, enums, sets.

    Used as ``json.dumps(..., default=json_default)`` so callers may hand over ``q`` as a numpy
    array instead of converting every message themselves.

    Raises:
        TypeError: The value has no JSON form (``json``'s own contract for ``default``).
    """
    if isinstance(value, Enum):
        return value.name
    if isinstance(value, set | frozenset):
        return sorted(value)
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist):
        return tolist()
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def finite(value: Any) -> Any:
    """Return ``value`` as plain JSON data with every NaN or infinity replaced by ``None``.

    JSON (and Foxglove) have neither; numpy arrays and scalars become lists and numbers first.
    """
    tolist = getattr(value, "tolist", None)
    if callable(tolist):
        value = tolist()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {key: finite(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [finite(item) for item in value]
    return value


# One encoder for every message (json.dumps makes a new one per call when given options).
_ENCODER = json.JSONEncoder(separators=(",", ":"), allow_nan=False, default=json_default)


def _encode(topic: str, message: Mapping[str, Any]) -> bytes:
    """Encode a message as compact UTF-8 JSON; non-finite numbers become ``null``.

    Raises:
        UsageError: The message holds a value with no JSON form.
    """
    try:
        try:
            text = _ENCODER.encode(message)
        except ValueError:
            # Only the rare message with a NaN pays for the walk; Foxglove cannot parse NaN.
            text = json.dumps(finite(message), separators=(",", ":"), default=json_default)
    except TypeError as exc:
        raise UsageError(f"{topic}: message is not JSON serialisable: {exc}") from exc
    return text.encode("utf-8")


class RecordingDamage(NamedTuple):
    """A stretch of a recording that could not be read and was skipped."""

    offset: int  # [byte] where the skipped stretch starts in the file (0: not known)
    length: int  # [byte] of file skipped (0 when messages were dropped for want of their channel)
    chunks: int  # chunk records lost with it (a stretch whose record framing is lost counts as one)
    problem: str


class DamagedRecordingWarning(UserWarning):
    """Issued by :func:`read_messages` for each damaged stretch it skips, unless told otherwise."""


def describe_damage(damage: Sequence[RecordingDamage]) -> str:
    """Say in one line what a read skipped.

    Returns:
        e.g. ``"skipped 1 damaged chunk at byte offset 53211 (CRC mismatch ...)"``.
    """
    parts: list[str] = []
    in_chunks = [item for item in damage if item.chunks]
    if in_chunks:
        count = sum(item.chunks for item in in_chunks)
        offsets = ", ".join(str(item.offset) for item in in_chunks[:5])
        if len(in_chunks) > 5:
            offsets += ", …"
        noun = "chunk" if count == 1 else "chunks"
        where = "byte offset" if len(in_chunks) == 1 else "byte offsets"
        parts.append(f"skipped {count} damaged {noun} at {where} {offsets} ({in_chunks[0].problem})")
    for item in damage:
        if not item.chunks:
            parts.append(f"{item.problem} (byte offset {item.offset})" if item.offset else item.problem)
    return "; ".join(parts)


_MAGIC = b"\x89MCAP0\r\n"
_RECORD_HEADER = struct.Struct("<BQ")  # opcode, record length
# Message record: record header, then channel id, sequence, log time, publish time (then the data).
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")
# Record header, message start and end time, uncompressed size and CRC, compression name length.
_CHUNK_HEADER = struct.Struct("<BQQQQII")
_FOOTER = struct.Struct("<BQQQI")  # record header, summary start, summary offset start, summary CRC
_CHUNK_SIZE = 1024 * 1024  # [byte] of uncompressed records at which a chunk is closed anyway
_MAX_CHUNK_SIZE = 256 * 1024 * 1024  # [byte] uncompressed; a chunk claiming more is taken as damage
_COMPRESSIONS = (b"", b"zstd", b"lz4")
_KNOWN_OPCODES = frozenset(Opcode) | frozenset(range(0x80, 0x100))  # 0x80-0xff: private records
_SCAN_WINDOW = 1024 * 1024  # [byte] read at a time while looking for the next chunk


def _record_bytes(*records: McapRecord) -> bytes:
    """Serialise MCAP records."""
    builder = RecordBuilder()
    for record in records:
        record.write(builder)
    return _take(builder)


def _take(builder: RecordBuilder) -> bytes:
    """Return what a record builder holds, and empty it."""
    data: bytes = builder.end()  # type: ignore[no-untyped-call]  # mcap leaves it unannotated
    return data


class _McapWriter:
    """Write MCAP in saytree's layout to a seekable binary stream (used by recorder and recovery).

    Schemas and channels are records of their own, written just before the first chunk that uses
    them; messages go into the open chunk until :meth:`write_chunk`. With ``provisional_end``,
    each write ends the file with a data-end record, a footer without summary and the closing
    magic, and the next write first cuts those off: between two writes the file is valid MCAP.

    Raises:
        OSError: From the stream, on any write.
    """

    def __init__(self, stream: IO[bytes], *, library: str, provisional_end: bool) -> None:
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self.chunks_written = 0
        self._stream = stream
        self._provisional_end = provisional_end
        self._compressor = zstandard.ZstdCompressor(level=1)  # fast: a chunk a sim second, mostly JSON
        self._chunk_indexes: list[ChunkIndex] = []
        self._channel_counts: dict[int, int] = {}
        self._message_count = 0
        self._start_time = self._end_time = 0  # [ns] over every message
        self._pending = RecordBuilder()  # schema and channel records not yet in the file
        self._chunk: list[bytes] = []  # the open chunk's records, joined when it is written
        self._chunk_bytes = 0  # [byte] in them
        self._index: dict[int, list[tuple[int, int]]] = {}  # channel -> (log time [ns], offset)
        self._chunk_start_time = self._chunk_end_time = 0  # [ns] of the open chunk
        self._data_end = 0  # [byte] where the next data record goes
        # Metadata and attachment records not yet in the file: (where in the pending bytes, its length, record).
        self._pending_indexed: list[tuple[int, int, Metadata | Attachment]] = []
        self._metadata_indexes: list[MetadataIndex] = []
        self._attachment_indexes: list[AttachmentIndex] = []
        self._write(_MAGIC + _record_bytes(Header(profile="", library=library)), final=False)

    @property
    def chunk_size(self) -> int:
        """Uncompressed bytes in the open chunk."""
        return self._chunk_bytes

    @property
    def chunk_span(self) -> int:
        """Log time the open chunk spans [ns] (0 when it is empty)."""
        return self._chunk_end_time - self._chunk_start_time if self._index else 0

    def add_schema(self, schema: Schema) -> None:
        """Add a schema; it is written before the next chunk."""
        self.schemas[schema.id] = schema
        schema.write(self._pending)

    def add_channel(self, channel: Channel) -> None:
        """Add a channel (its schema first); it is written before the next chunk."""
        self.channels[channel.id] = channel
        channel.write(self._pending)

    def add_metadata(self, metadata: Metadata) -> None:
        """Add a metadata record; it is written before the next chunk and indexed in the summary."""
        self._add_indexed(metadata)

    def add_attachment(self, attachment: Attachment) -> None:
        """Add an attachment record; it is written before the next chunk and indexed in the summary."""
        self._add_indexed(attachment)

    def _add_indexed(self, record: Metadata | Attachment) -> None:
        start = int(self._pending.count)
        record.write(self._pending)
        self._pending_indexed.append((start, int(self._pending.count) - start, record))

    def add_message(self, message: Message) -> None:
        """Add a message to the open chunk."""
        self.add_message_fields(
            message.channel_id, message.sequence, message.log_time, message.publish_time, message.data
        )

    def add_message_fields(
        self, channel_id: int, sequence: int, log_time: int, publish_time: int, data: bytes
    ) -> None:
        """Add a message to the open chunk, from its fields (the recorder's path: one pack, one copy)."""
        if not self._index:
            self._chunk_start_time = self._chunk_end_time = log_time
        elif log_time < self._chunk_start_time:
            self._chunk_start_time = log_time
        elif log_time > self._chunk_end_time:
            self._chunk_end_time = log_time
        if self._message_count == 0:
            self._start_time = self._end_time = log_time
        elif log_time < self._start_time:
            self._start_time = log_time
        elif log_time > self._end_time:
            self._end_time = log_time
        self._message_count += 1
        self._channel_counts[channel_id] = self._channel_counts.get(channel_id, 0) + 1
        self._index.setdefault(channel_id, []).append((log_time, self._chunk_bytes))
        self._chunk.append(
            _MESSAGE_HEAD.pack(Opcode.MESSAGE, 22 + len(data), channel_id, sequence, log_time, publish_time)
        )
        self._chunk.append(data)
        self._chunk_bytes += _MESSAGE_HEAD.size + len(data)

    def write_chunk(self) -> None:
        """Write the pending schemas and channels and the open chunk, if there is anything new."""
        if self._pending.count or self._index:
            self._write(self._take_data(), final=False)

    def finish(self) -> None:
        """Write what is pending, then the summary, the footer and the closing magic."""
        self._write(self._take_data(), final=True)

    def _take_data(self) -> bytes:
        """Serialise the pending records and the open chunk with its message indexes."""
        data = _take(self._pending)
        for start, length, record in self._pending_indexed:
            offset = self._data_end + start
            if isinstance(record, Metadata):
                self._metadata_indexes.append(MetadataIndex(offset=offset, length=length, name=record.name))
            else:
                self._attachment_indexes.append(
                    AttachmentIndex(
                        offset=offset,
                        length=length,
                        log_time=record.log_time,
                        create_time=record.create_time,
                        data_size=len(record.data),
                        name=record.name,
                        media_type=record.media_type,
                    )
                )
        self._pending_indexed.clear()
        if not self._index:
            return data
        records = b"".join(self._chunk)
        self._chunk.clear()
        self._chunk_bytes = 0
        compressed = self._compressor.compress(records)
        chunk = _record_bytes(
            Chunk(
                compression="zstd",
                data=compressed,
                message_start_time=self._chunk_start_time,
                message_end_time=self._chunk_end_time,
                uncompressed_crc=zlib.crc32(records),
                uncompressed_size=len(records),
            )
        )
        chunk_offset = self._data_end + len(data)
        indexes_offset = chunk_offset + len(chunk)
        offsets: dict[int, int] = {}
        builder = RecordBuilder()
        for channel_id, entries in self._index.items():
            offsets[channel_id] = indexes_offset + builder.count
            MessageIndex(channel_id=channel_id, records=entries).write(builder)
        indexes = _take(builder)
        self._chunk_indexes.append(
            ChunkIndex(
                message_start_time=self._chunk_start_time,
                message_end_time=self._chunk_end_time,
                chunk_start_offset=chunk_offset,
                chunk_length=len(chunk),
                message_index_offsets=offsets,
                message_index_length=len(indexes),
                compression="zstd",
                compressed_size=len(compressed),
                uncompressed_size=len(records),
            )
        )
        self._index = {}
        self.chunks_written += 1
        return data + chunk + indexes

    def _write(self, data: bytes, *, final: bool) -> None:
        """Cut off the provisional end, then write ``data`` and the end of the file."""
        self._stream.seek(self._data_end)
        self._stream.truncate()
        self._data_end += len(data)
        if final:
            data += self._summary_and_footer()
        elif self._provisional_end:
            data += _record_bytes(DataEnd(data_section_crc=0), Footer(0, 0, 0)) + _MAGIC
        self._stream.write(data)
        self._stream.flush()

    def _summary_and_footer(self) -> bytes:
        """Serialise the data-end record, the summary section, the footer and the closing magic."""
        data_end = _record_bytes(DataEnd(data_section_crc=0))
        summary_start = self._data_end + len(data_end)
        statistics = Statistics(
            attachment_count=len(self._attachment_indexes),
            channel_count=len(self.channels),
            channel_message_counts=dict(self._channel_counts),
            chunk_count=len(self._chunk_indexes),
            message_count=self._message_count,
            message_end_time=self._end_time,
            message_start_time=self._start_time,
            metadata_count=len(self._metadata_indexes),
            schema_count=len(self.schemas),
        )
        groups: list[tuple[Opcode, Sequence[McapRecord]]] = [
            (Opcode.SCHEMA, list(self.schemas.values())),
            (Opcode.CHANNEL, list(self.channels.values())),
            (Opcode.STATISTICS, [statistics]),
            (Opcode.CHUNK_INDEX, self._chunk_indexes),
            (Opcode.ATTACHMENT_INDEX, self._attachment_indexes),
            (Opcode.METADATA_INDEX, self._metadata_indexes),
        ]
        summary = b""
        summary_offsets: list[McapRecord] = []
        for opcode, records in groups:
            if records:
                group = _record_bytes(*records)
                summary_offsets.append(
                    SummaryOffset(
                        group_opcode=opcode,
                        group_start=summary_start + len(summary),
                        group_length=len(group),
                    )
                )
                summary += group
        summary_offset_start = summary_start + len(summary)
        summary += _record_bytes(*summary_offsets)
        footer = _FOOTER.pack(
            Opcode.FOOTER, _FOOTER.size - _RECORD_HEADER.size, summary_start, summary_offset_start, 0
        )
        crc = zlib.crc32(footer[:-4], zlib.crc32(summary))  # the footer's own CRC field excluded
        return data_end + summary + footer[:-4] + struct.pack("<I", crc) + _MAGIC


class Recorder:
    """Write a run's topics to an MCAP file that Foxglove opens and a killed run leaves readable.

    The file is created (an existing file is overwritten) when the recorder is made. Channels and
    their schemas are registered on a topic's first message, so a recording lists only the topics
    that were used. Each time a chunk is written the file also gets a provisional end (a footer
    without summary), so a killed run leaves a valid, unindexed MCAP file; call :meth:`close` (or
    use the recorder as a context manager) to write the summary that indexes it.

    Messages are written with sim times; the file's log times are the epoch plus sim time (see
    the module docstring). The epoch is fixed by the first message (or by :meth:`epoch_for`, or
    given), before anything is written.

    Not thread-safe: the executive writes from its tick loop.

    Args:
        path: The ``.mcap`` file to create.
        flush_period: Longest span of log time an open chunk may cover before it is closed and
            written out [sim s]; the most a killed process can lose.
        fsync: Also ``fsync`` the file after each chunk. Surviving SIGKILL only needs the data
            handed to the kernel, which always happens; ``fsync`` guards against power loss at
            the cost of a disk sync per chunk.
        topics: Topic -> JSON Schema of the topics this recorder accepts (default
            :data:`RECORDED_TOPICS`: the recording table and the Foxglove channels).
        epoch_ns: Wall-clock time of sim time 0 [ns since the Unix epoch]; ``None`` (default):
            fixed by the first message, as the wall clock then less its sim time.
        rates: Topic -> most messages per sim second [Hz] kept on it (the first message, then
            none sooner than a period after the last one kept); topics not named keep every
            message. :meth:`decimated` makes the usual one.

    Attributes:
        path: The file being written.
        messages_written: Messages accepted so far.

    Raises:
        UsageError: ``flush_period`` is not positive, or ``epoch_ns`` is negative.
        RecordingError: The file cannot be created.
    """

    def __init__(
        self,
        path: str | Path,
        *,
        flush_period: float = 1.0,  # [sim s]
        fsync: bool = False,
        topics: Mapping[str, Mapping[str, Any]] = RECORDED_TOPICS,
        epoch_ns: int | None = None,
        rates: Mapping[str, float] | None = None,  # [Hz] by topic
    ) -> None:
        if not flush_period > 0.0:
            raise UsageError(f"flush_period must be > 0 s, got {flush_period}")
        self._periods: dict[str, float] = {}  # [s] by decimated topic
        for topic, rate in (rates or {}).items():
            if not (rate > 0.0 and math.isfinite(rate)):
                raise UsageError(f"the recording rate of {topic} must be > 0 Hz, got {rate}")
            self._periods[topic] = 1.0 / rate
        self._kept_at: dict[str, float] = {}  # [sim s] last message kept, by decimated topic
        self._last_time = 0.0  # [sim s] of the last message offered
        if epoch_ns is not None and epoch_ns < 0:
            raise UsageError(f"epoch_ns must be ≥ 0, got {epoch_ns}")
        self.path = Path(path)
        self.messages_written = 0
        self._epoch_ns = epoch_ns
        self._epoch_written = False
        self._flush_period_ns = round(flush_period * 1e9)
        self._fsync = fsync
        self._topics = topics
        self._required = {topic: frozenset(schema.get("required", ())) for topic, schema in topics.items()}
        self._channels: dict[str, int] = {}
        self._sequences: dict[str, int] = {}
        self._closed = False
        try:
            self._stream = self.path.open("wb")
        except OSError as exc:
            raise RecordingError(path, f"cannot create the recording: {exc.strerror or exc}") from exc
        try:
            self._writer = _McapWriter(self._stream, library="saytree", provisional_end=True)
        except OSError as exc:
            self._stream.close()
            raise RecordingError(path, f"cannot write the recording: {exc.strerror or exc}") from exc

    @classmethod
    def decimated(cls, path: str | Path, joint_rate: float | None, **options: Any) -> Recorder:
        """A recorder keeping joint states, base state and ``/tf`` at most ``joint_rate`` [Hz].

        ``None`` keeps every message (one per tick). Everything else is always kept whole.

        Raises:
            UsageError: ``joint_rate`` is not positive (and what :class:`Recorder` raises).
        """
        rates = dict.fromkeys(JOINT_RATE_TOPICS, joint_rate) if joint_rate is not None else None
        return cls(path, rates=rates, **options)

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def wants(self, topic: str, log_time: float | None = None) -> bool:
        """Whether a message on ``topic`` at ``log_time`` (default: the latest message's) would be kept.

        Lets a producer skip making a message its decimation would drop.
        """
        period = self._periods.get(topic)
        if period is None:
            return True
        kept = self._kept_at.get(topic)
        when = self._last_time if log_time is None else log_time
        return kept is None or when >= kept + period - _RATE_SLACK

    def _keep(self, topic: str, log_time: float) -> bool:
        """Decimation: whether to write this message (and note it as kept)."""
        if topic not in self._periods:
            return True
        if not self.wants(topic, log_time):
            return False
        self._kept_at[topic] = log_time
        return True

    def write(self, topic: str, message: Mapping[str, Any], log_time: float) -> None:
        """Record one message.

        Args:
            topic: One of the recorder's topics.
            message: The message; it must carry the keys its schema requires.
            log_time: Sim time the message belongs to [s], ≥ 0.

        Raises:
            UsageError: Unknown topic, missing keys, a value with no JSON form, a negative time,
                or the recorder is closed.
            RecordingError: A chunk was due and could not be written.
        """
        if self._closed:
            raise UsageError(f"{self.path}: recorder is closed")
        required = self._required.get(topic)
        if required is None:
            known = ", ".join(sorted(self._topics))
            raise UsageError(f"unknown recording topic {topic!r} (known: {known})")
        missing = required.difference(message)
        if missing:
            raise UsageError(f"{topic}: message lacks {', '.join(sorted(missing))}")
        if not log_time >= 0.0:
            raise UsageError(f"{topic}: log time must be ≥ 0 s, got {log_time}")
        self._last_time = log_time
        if self._keep(topic, log_time):
            self._add(topic, _encode(topic, message), log_time)

    def write_json(self, topic: str, data: bytes, log_time: float) -> None:
        """Record one message already encoded as UTF-8 JSON (trusted: its keys are not checked).

        For producers that encode once for several sinks (the Foxglove channels).

        Raises:
            UsageError: Unknown topic, a negative time, or the recorder is closed.
            RecordingError: A chunk was due and could not be written.
        """
        if self._closed:
            raise UsageError(f"{self.path}: recorder is closed")
        if topic not in self._topics:
            known = ", ".join(sorted(self._topics))
            raise UsageError(f"unknown recording topic {topic!r} (known: {known})")
        if not log_time >= 0.0:
            raise UsageError(f"{topic}: log time must be ≥ 0 s, got {log_time}")
        self._last_time = log_time
        if self._keep(topic, log_time):
            self._add(topic, bytes(data), log_time)

    @property
    def epoch_ns(self) -> int | None:
        """Wall-clock time of sim time 0 [ns], once fixed (by the first message)."""
        return self._epoch_ns

    def epoch_for(self, sim_time: float) -> int:
        """Return the epoch [ns], fixing it now (wall clock less ``sim_time``) if it is not yet."""
        if self._epoch_ns is None:
            epoch = time.time_ns() - round(max(0.0, sim_time) * 1e9)
            self._epoch_ns = max(0, epoch - epoch % 1_000_000)  # whole milliseconds: reads better
        return self._epoch_ns

    def add_metadata(self, name: str, metadata: Mapping[str, str]) -> None:
        """Add a metadata record (string keys and values), written before the next chunk.

        Raises:
            UsageError: The recorder is closed, or a key or value is not a string.
        """
        if self._closed:
            raise UsageError(f"{self.path}: recorder is closed")
        if not all(isinstance(k, str) and isinstance(v, str) for k, v in metadata.items()):
            raise UsageError(f"metadata {name!r}: keys and values must be strings")
        self._writer.add_metadata(Metadata(name=name, metadata=dict(metadata)))

    def attach(self, name: str, data: bytes, media_type: str, log_time: float) -> None:
        """Add an attachment (a file carried along, e.g. the URDF), written before the next chunk.

        Raises:
            UsageError: The recorder is closed, or ``log_time`` is negative.
        """
        if self._closed:
            raise UsageError(f"{self.path}: recorder is closed")
        if not log_time >= 0.0:
            raise UsageError(f"attachment {name!r}: log time must be ≥ 0 s, got {log_time}")
        stamp = self.epoch_for(log_time) + round(log_time * 1e9)
        self._writer.add_attachment(
            Attachment(
                create_time=time.time_ns(), log_time=stamp, name=name, media_type=media_type, data=data
            )
        )

    def _add(self, topic: str, data: bytes, log_time: float) -> None:
        """Add one encoded message at a sim time; flush when the chunk is due."""
        epoch = self.epoch_for(log_time)
        if not self._epoch_written:
            self._epoch_written = True
            self._writer.add_metadata(
                Metadata(
                    name=EPOCH_METADATA,
                    metadata={
                        "epoch_ns": str(epoch),
                        "sim_start": f"{log_time:.9f}",
                        "log_time": "epoch_ns + sim time [ns]",
                        "started": _iso_utc(epoch + round(log_time * 1e9)),
                    },
                )
            )
        channel_id = self._channels.get(topic)
        if channel_id is None:
            channel_id = self._register(topic)
        log_time_ns = epoch + round(log_time * 1e9)
        sequence = self._sequences[topic] + 1
        self._sequences[topic] = sequence
        self._writer.add_message_fields(channel_id, sequence, log_time_ns, log_time_ns, data)
        self.messages_written += 1
        if self._writer.chunk_span >= self._flush_period_ns or self._writer.chunk_size >= _CHUNK_SIZE:
            self.flush()

    def flush(self) -> None:
        """Write the open chunk, with a provisional end, and hand it to the operating system.

        After it returns, a SIGKILL cannot take these messages away, and stock MCAP readers read
        the file as it stands.

        Raises:
            RecordingError: The file cannot be written.
        """
        if self._closed:
            return
        try:
            self._writer.write_chunk()
            if self._fsync:
                os.fsync(self._stream.fileno())
        except OSError as exc:
            raise RecordingError(self.path, f"cannot write the recording: {exc.strerror or exc}") from exc

    def close(self) -> None:
        """Write the last chunk, the summary and the footer, and close the file (idempotent).

        Raises:
            RecordingError: The file cannot be written.
        """
        if self._closed:
            return
        self._closed = True
        try:
            self._writer.finish()
            if self._fsync:
                os.fsync(self._stream.fileno())
        except OSError as exc:
            raise RecordingError(self.path, f"cannot write the recording: {exc.strerror or exc}") from exc
        finally:
            self._stream.close()

    def _register(self, topic: str) -> int:
        """Register the topic's schema and channel; returns the channel id."""
        schema = self._topics[topic]
        schema_id = len(self._writer.schemas) + 1
        self._writer.add_schema(
            Schema(
                id=schema_id,
                name=str(schema.get("title", topic.strip("/").replace("/", "."))),
                encoding=SchemaEncoding.JSONSchema,
                data=json.dumps(schema, separators=(",", ":")).encode("utf-8"),
            )
        )
        channel_id = len(self._writer.channels) + 1
        self._writer.add_channel(
            Channel(
                id=channel_id,
                topic=topic,
                message_encoding=MessageEncoding.JSON,
                schema_id=schema_id,
                metadata={"epoch_ns": str(self._epoch_ns)} if self._epoch_ns is not None else {},
            )
        )
        self._channels[topic] = channel_id
        self._sequences[topic] = 0
        return channel_id


def _iso_utc(stamp_ns: int) -> str:
    """A wall-clock time [ns] as ISO 8601 UTC to the millisecond."""
    seconds, ns = divmod(stamp_ns, 1_000_000_000)
    return time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(seconds)) + f".{ns // 1_000_000:03d}Z"


def encode_json(message: Mapping[str, Any]) -> bytes:
    """Encode a message as the recorder does: compact UTF-8 JSON, NaN and infinities as ``null``.

    Raises:
        UsageError: The message holds a value with no JSON form.
    """
    return _encode("message", message)


# -- reading ----------------------------------------------------------------------------------------


def _read_at(stream: IO[bytes], offset: int, size: int) -> bytes:
    """Read up to ``size`` bytes at ``offset``."""
    stream.seek(offset)
    return stream.read(size)


@contextmanager
def _opened(path: Path) -> Iterator[tuple[IO[bytes], int]]:
    """Open a recording for reading, checking that it is MCAP at all; yields ``(stream, size)``.

    Raises:
        RecordingError: The file is missing, unreadable, empty or not MCAP.
    """
    try:
        stream = path.open("rb")
        size = os.fstat(stream.fileno()).st_size
    except OSError as exc:
        raise RecordingError(path, f"cannot read the recording: {exc.strerror or exc}") from exc
    with stream:
        if size == 0:
            raise RecordingError(path, "empty file, not a recording")
        try:
            magic = stream.read(len(_MAGIC))
        except OSError as exc:
            raise RecordingError(path, f"cannot read the recording: {exc.strerror or exc}") from exc
        if magic != _MAGIC:
            raise RecordingError(path, "not an MCAP file (bad magic)")
        yield stream, size


def _summary_start(stream: IO[bytes], size: int) -> int:
    """Return where the summary section starts, per the footer; 0 when there is none or no footer."""
    if size < 2 * len(_MAGIC) + _FOOTER.size:
        return 0
    end = _read_at(stream, size - _FOOTER.size - len(_MAGIC), _FOOTER.size + len(_MAGIC))
    if end[_FOOTER.size :] != _MAGIC:
        return 0
    opcode, length, summary_start, _, _ = _FOOTER.unpack(end[: _FOOTER.size])
    footer_length = _FOOTER.size - _RECORD_HEADER.size
    if opcode != Opcode.FOOTER or length != footer_length or not 0 < summary_start < size:
        return 0
    return int(summary_start)


def _chunk_fits(stream: IO[bytes], offset: int, size: int) -> bool:
    """Whether a well-formed chunk record header starts at ``offset`` (its lengths all agree)."""
    head = _read_at(stream, offset, _CHUNK_HEADER.size)
    if len(head) < _CHUNK_HEADER.size:
        return False
    opcode, length, _, _, uncompressed_size, _, compression_length = _CHUNK_HEADER.unpack(head)
    if opcode != Opcode.CHUNK or compression_length > 4 or offset + _RECORD_HEADER.size + length > size:
        return False
    rest = _read_at(stream, offset + _CHUNK_HEADER.size, compression_length + 8)
    if len(rest) < compression_length + 8 or rest[:compression_length] not in _COMPRESSIONS:
        return False
    (records_length,) = struct.unpack("<Q", rest[compression_length:])
    fields = _CHUNK_HEADER.size - _RECORD_HEADER.size + compression_length + 8
    return bool(fields + records_length == length and uncompressed_size <= _MAX_CHUNK_SIZE)


def _next_chunk(stream: IO[bytes], start: int, size: int) -> int | None:
    """Find the first well-formed chunk record at or after ``start``: where reading resumes."""
    position = start
    chunk_opcode = bytes([Opcode.CHUNK])
    while position < size:
        window = _read_at(stream, position, _SCAN_WINDOW)
        found = window.find(chunk_opcode)
        while found >= 0:
            if _chunk_fits(stream, position + found, size):
                return position + found
            found = window.find(chunk_opcode, found + 1)
        position += len(window)
    return None


def _chunk_records(body: bytes) -> list[McapRecord]:
    """Decompress a chunk record's body and split it into its records, checking its CRC.

    Raises:
        McapError, ValueError, OverflowError, struct.error, zstandard.ZstdError, RuntimeError:
            It is damaged.
    """
    chunk = Chunk.read(ReadDataStream(io.BytesIO(body)))
    if chunk.uncompressed_size > _MAX_CHUNK_SIZE:
        raise ValueError(f"chunk claims {chunk.uncompressed_size} bytes uncompressed")
    if chunk.compression == "zstd":
        frame_size = zstandard.frame_content_size(chunk.data)
        if frame_size not in (-1, chunk.uncompressed_size):
            raise ValueError(f"zstd frame of {frame_size} bytes in a chunk of {chunk.uncompressed_size}")
    records: list[McapRecord] = breakup_chunk(chunk, validate_crc=True)
    return records


_DAMAGE_ERRORS = (McapError, ValueError, OverflowError, struct.error, zstandard.ZstdError, RuntimeError)
_DATA_OPCODES = frozenset(
    (Opcode.CHUNK, Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE, Opcode.METADATA, Opcode.ATTACHMENT)
)


def _problem(exc: BaseException) -> str:
    """Word a decoding error for a person."""
    text = str(exc) or type(exc).__name__
    return text if len(text) <= 80 else text[:77] + "..."


class _Block(NamedTuple):
    """The messages of one chunk, or one message outside chunks, with their channels."""

    in_chunk: bool
    messages: list[tuple[Channel, Message]]


@dataclass
class _Scan:
    """One walk over a recording's records: its messages, and what it found on the way.

    Attributes:
        path: The file.
        on_damage: Called with each stretch skipped.
        schemas: Schema id -> schema, as met (the summary's fill in for lost ones).
        channels: Channel id -> channel, as met (likewise).
        truncated: The file ends inside a record: its writer stopped while writing.
        chunks: Chunks read whole.
        metadata: Metadata records, as met.
        attachments: Attachment records, as met.
        epoch_ns: The run's epoch from its ``saytree`` metadata record (0 until one is met).
    """

    path: Path
    on_damage: Callable[[RecordingDamage], None]
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    truncated: bool = False
    chunks: int = 0
    metadata: list[Metadata] = field(default_factory=list)
    attachments: list[Attachment] = field(default_factory=list)
    epoch_ns: int = 0
    _summary_schemas: dict[int, Schema] = field(default_factory=dict)
    _summary_channels: dict[int, Channel] = field(default_factory=dict)
    _lost: dict[int, tuple[int, int]] = field(default_factory=dict)  # channel -> (offset, count)

    def schema(self, schema_id: int) -> Schema | None:
        """The schema with this id, from the data or else the summary."""
        return self.schemas.get(schema_id) or self._summary_schemas.get(schema_id)

    def epoch_of(self, channel: Channel) -> int:
        """The epoch [ns] a channel's log times count from: its own metadata's, else the run's."""
        value = channel.metadata.get("epoch_ns")
        if value is not None and value.isdigit():
            return int(value)
        return self.epoch_ns

    def blocks(self) -> Iterator[_Block]:
        """Yield the recording's chunks and loose messages in file order, skipping damage.

        Raises:
            RecordingError: The file is missing, unreadable, empty or not MCAP.
        """
        with _opened(self.path) as (stream, size):
            try:
                yield from self._walk(stream, size)
            except OSError as exc:
                raise RecordingError(self.path, f"cannot read the recording: {exc.strerror or exc}") from exc
        for channel_id, (first, count) in self._lost.items():
            problem = f"{count} messages on channel {channel_id} dropped: its channel record is lost"
            self.on_damage(RecordingDamage(first, 0, 0, problem))

    def _walk(self, stream: IO[bytes], size: int) -> Iterator[_Block]:
        """Walk the records from the header to the end of the data section (see :meth:`blocks`)."""
        self._read_summary(stream, size)
        offset = len(_MAGIC)
        while offset < size:
            head = _read_at(stream, offset, _RECORD_HEADER.size)
            if len(head) < _RECORD_HEADER.size:
                self.truncated = True
                break
            opcode, length = _RECORD_HEADER.unpack(head)
            end = offset + _RECORD_HEADER.size + length
            if opcode not in _KNOWN_OPCODES or end > size:
                resume = _next_chunk(stream, offset + 1, size)
                if resume is None and opcode in _KNOWN_OPCODES:
                    self.truncated = True  # the record a killed writer did not finish
                    break
                problem = (
                    f"no record can start with opcode {opcode:#04x}"
                    if opcode not in _KNOWN_OPCODES
                    else f"a record of {length} bytes overruns the file"
                )
                stop = size if resume is None else resume
                self.on_damage(RecordingDamage(offset, stop - offset, 1, problem))
                offset = stop
                continue
            if opcode in (Opcode.DATA_END, Opcode.FOOTER):
                break
            if opcode in _DATA_OPCODES:
                body = _read_at(stream, offset + _RECORD_HEADER.size, length)
                try:
                    block = self._decode(opcode, length, body, offset)
                except _DAMAGE_ERRORS as exc:
                    end = self._skip(stream, size, offset, end, opcode, _problem(exc))
                else:
                    if block.messages:
                        yield block
            offset = end

    def _skip(self, stream: IO[bytes], size: int, offset: int, end: int, opcode: int, problem: str) -> int:
        """Report a record that would not decode; return where reading resumes.

        Its end is trusted when a sane record follows it; otherwise its framing is taken as
        damaged too and reading resumes at the next well-formed chunk.
        """
        head = _read_at(stream, end, _RECORD_HEADER.size)
        sane = end == size or (
            len(head) == _RECORD_HEADER.size
            and head[0] in _KNOWN_OPCODES
            and end + _RECORD_HEADER.size + _RECORD_HEADER.unpack(head)[1] <= size
        )
        if not sane:
            resume = _next_chunk(stream, offset + 1, size)
            end = size if resume is None else resume
        chunks = 1 if opcode == Opcode.CHUNK or not sane else 0
        if not chunks:
            problem = f"damaged {Opcode(opcode).name.lower()} record skipped: {problem}"
        self.on_damage(RecordingDamage(offset, end - offset, chunks, problem))
        return end

    def _decode(self, opcode: int, length: int, body: bytes, offset: int) -> _Block:
        """Decode a chunk, schema, channel or message record's body.

        Raises:
            McapError, ValueError, OverflowError, struct.error, zstandard.ZstdError, RuntimeError:
            It is damaged.
        """
        if opcode == Opcode.CHUNK:
            records = _chunk_records(body)
            self.chunks += 1
        elif opcode == Opcode.MESSAGE:
            records = [Message.read(ReadDataStream(io.BytesIO(body)), length)]
        elif opcode == Opcode.SCHEMA:
            records = [Schema.read(ReadDataStream(io.BytesIO(body)))]
        elif opcode == Opcode.METADATA:
            metadata = Metadata.read(ReadDataStream(io.BytesIO(body)))
            self.metadata.append(metadata)
            epoch = metadata.metadata.get("epoch_ns", "")
            if metadata.name == EPOCH_METADATA and epoch.isdigit():
                self.epoch_ns = int(epoch)
            return _Block(False, [])
        elif opcode == Opcode.ATTACHMENT:
            self.attachments.append(Attachment.read(ReadDataStream(io.BytesIO(body))))
            return _Block(False, [])
        else:
            records = [Channel.read(ReadDataStream(io.BytesIO(body)))]
        messages: list[tuple[Channel, Message]] = []
        for record in records:
            if isinstance(record, Schema):
                self.schemas[record.id] = record
            elif isinstance(record, Channel):
                self.channels[record.id] = record
            elif isinstance(record, Message):
                channel = self.channels.get(record.channel_id) or self._summary_channels.get(
                    record.channel_id
                )
                if channel is not None:
                    messages.append((channel, record))
                else:
                    first, count = self._lost.get(record.channel_id, (offset, 0))
                    self._lost[record.channel_id] = (first, count + 1)
        return _Block(opcode == Opcode.CHUNK, messages)

    def _read_summary(self, stream: IO[bytes], size: int) -> None:
        """Keep the summary's schemas and channels, if the file has a summary that reads."""
        summary_start = _summary_start(stream, size)
        if not summary_start:
            return
        summary = _read_at(stream, summary_start, size - summary_start - _FOOTER.size - len(_MAGIC))
        source = ReadDataStream(io.BytesIO(summary))
        try:
            while source.count < len(summary):
                opcode, length = _RECORD_HEADER.unpack(source.read(_RECORD_HEADER.size))
                body = ReadDataStream(io.BytesIO(source.read(length)))
                if opcode == Opcode.SCHEMA:
                    schema = Schema.read(body)
                    self._summary_schemas[schema.id] = schema
                elif opcode == Opcode.CHANNEL:
                    channel = Channel.read(body)
                    self._summary_channels[channel.id] = channel
        except _DAMAGE_ERRORS:
            return  # the summary only fills in for lost records; a damaged one is ignored


def is_complete(path: str | Path) -> bool:
    """Return whether a recording was closed: it ends with a footer that points at a summary.

    A recording whose writer was killed ends with no footer, or with the provisional footer
    (no summary) the recorder writes after each chunk.

    Raises:
        RecordingError: The file is missing, unreadable, empty or not MCAP.
    """
    path = Path(path)
    with _opened(path) as (stream, size):
        try:
            return _summary_start(stream, size) > 0
        except OSError as exc:
            raise RecordingError(path, f"cannot read the recording: {exc.strerror or exc}") from exc


def read_messages(
    path: str | Path, *, on_damage: Callable[[RecordingDamage], None] | None = None
) -> Iterator[RecordedMessage]:
    """Yield a recording's JSON messages in file order (log-time order for saytree's recordings).

    A file whose writer was killed (no summary, maybe half a record at the end) is read up to its
    last complete record, without error: that is every chunk the recorder had written. A damaged
    chunk is skipped and reading goes on with the next one. Channels that are not JSON-encoded
    are skipped.

    Args:
        path: The ``.mcap`` file.
        on_damage: Called with each damaged stretch skipped; by default each one is issued as a
            :class:`DamagedRecordingWarning`.

    Yields:
        ``(topic, message, log_time)`` with ``log_time`` in sim seconds (the epoch subtracted).

    Raises:
        RecordingError: The file is missing, unreadable, empty or not MCAP, or a message in an
            intact chunk is not JSON.
    """
    path = Path(path)
    unreported: list[RecordingDamage] = []
    scan = _Scan(path, on_damage or unreported.append)
    for block in scan.blocks():
        while unreported:  # warned from here, so that the warning names the caller's line
            damage = unreported.pop(0)
            warnings.warn(f"{path}: {describe_damage([damage])}", DamagedRecordingWarning, stacklevel=2)
        for channel, record in block.messages:
            if channel.message_encoding == MessageEncoding.JSON:
                yield _decode(path, channel, record, scan.epoch_of(channel))
    for damage in unreported:
        warnings.warn(f"{path}: {describe_damage([damage])}", DamagedRecordingWarning, stacklevel=2)


def _decode(path: Path, channel: Channel, record: Message, epoch_ns: int = 0) -> RecordedMessage:
    """Decode one JSON message record; its log time less the epoch, in sim seconds.

    Raises:
        RecordingError: The message is not valid JSON.
    """
    log_time = (record.log_time - epoch_ns) / 1e9
    try:
        message = json.loads(record.data)
    except ValueError as exc:
        raise RecordingError(path, f"{channel.topic} at {log_time:.3f} s: invalid JSON: {exc}") from exc
    return RecordedMessage(channel.topic, message, log_time)


# -- recovery ---------------------------------------------------------------------------------------


class Recovery(NamedTuple):
    """What :func:`recover` read and wrote."""

    target: Path  # the indexed copy
    messages: int  # messages copied
    chunks: int  # chunks written
    first_time: float | None  # [sim s] of the earliest message copied (the epoch subtracted)
    last_time: float | None  # [sim s] of the latest
    was_complete: bool  # whether the input had been closed (it had its summary already)
    damage: tuple[RecordingDamage, ...]  # what was skipped


def recovered_path(source: str | Path) -> Path:
    """Return the default name of a recording's recovered copy: ``run.mcap`` -> ``run.recovered.mcap``."""
    source = Path(source)
    return source.with_name(f"{source.stem}.recovered{source.suffix or '.mcap'}")


def recover(source: str | Path, target: str | Path | None = None, *, overwrite: bool = False) -> Recovery:
    """Write an indexed, closed copy of a recording, with every message that can be read.

    The copy has the input's schemas, channels, metadata and attachments, one chunk for each of
    its intact chunks, and a summary with chunk indexes and statistics, so stock MCAP readers and
    Foxglove read it fast.
    Damaged chunks are skipped. The copy is written to a temporary file and renamed into place.

    Args:
        source: The recording, closed, killed or damaged.
        target: The copy to write (default :func:`recovered_path` of ``source``).
        overwrite: Replace ``target`` if it exists. The input is never replaced.

    Returns:
        What was copied and skipped.

    Raises:
        RecordingError: The input is not a readable recording, the target is the input, exists
            (without ``overwrite``) or cannot be written.
    """
    source = Path(source)
    target = recovered_path(source) if target is None else Path(target)
    was_complete = is_complete(source)  # the input is a recording before anything is written
    if target.resolve() == source.resolve() or (target.exists() and target.samefile(source)):
        raise RecordingError(target, "is the input; recover writes a copy, choose another output")
    if target.is_dir():
        raise RecordingError(target, "is a directory")
    if target.exists() and not overwrite:
        raise RecordingError(target, "already exists, not overwritten (saytree recover --force replaces it)")
    damage: list[RecordingDamage] = []
    scan = _Scan(source, damage.append)
    temporary = target.with_name(f".{target.name}.{os.getpid()}.partial")
    count = 0
    first_time = last_time = 0  # [sim ns]
    copied = (0, 0)  # metadata and attachment records copied so far
    try:
        with temporary.open("wb") as stream:
            writer = _McapWriter(stream, library="saytree recover", provisional_end=False)
            for block in scan.blocks():
                copied = _copy_extras(scan, writer, copied)
                for channel, message in block.messages:
                    if channel.id not in writer.channels:
                        _copy_channel(scan, writer, channel, damage)
                    writer.add_message(message)
                    sim_time = message.log_time - scan.epoch_of(channel)
                    first_time = sim_time if count == 0 else min(first_time, sim_time)
                    last_time = max(last_time, sim_time)
                    count += 1
                    if writer.chunk_size >= _CHUNK_SIZE:
                        writer.write_chunk()
                if block.in_chunk:
                    writer.write_chunk()
            _copy_extras(scan, writer, copied)
            writer.finish()
        temporary.replace(target)
    except OSError as exc:
        raise RecordingError(target, f"cannot write the recovered copy: {exc.strerror or exc}") from exc
    finally:
        temporary.unlink(missing_ok=True)
    return Recovery(
        target=target,
        messages=count,
        chunks=writer.chunks_written,
        first_time=first_time / 1e9 if count else None,
        last_time=last_time / 1e9 if count else None,
        was_complete=was_complete,
        damage=tuple(damage),
    )


def _copy_extras(scan: _Scan, writer: _McapWriter, copied: tuple[int, int]) -> tuple[int, int]:
    """Give the copy the metadata and attachment records the scan met since the last call."""
    metadata, attachments = copied
    for record in scan.metadata[metadata:]:
        writer.add_metadata(record)
    for attachment in scan.attachments[attachments:]:
        writer.add_attachment(attachment)
    return len(scan.metadata), len(scan.attachments)


def _copy_channel(scan: _Scan, writer: _McapWriter, channel: Channel, damage: list[RecordingDamage]) -> None:
    """Give the copy a channel and its schema; a channel whose schema is lost keeps none."""
    if channel.schema_id and channel.schema_id not in writer.schemas:
        schema = scan.schema(channel.schema_id)
        if schema is not None:
            writer.add_schema(schema)
        else:
            damage.append(
                RecordingDamage(
                    0, 0, 0, f"channel {channel.topic} copied without its schema {channel.schema_id} (lost)"
                )
            )
            channel = Channel(
                id=channel.id,
                topic=channel.topic,
                message_encoding=channel.message_encoding,
                metadata=channel.metadata,
                schema_id=0,
            )
    writer.add_channel(channel)


__all__ = [
    "EPOCH_METADATA",
    "JOINT_RATE_TOPICS",
    "RECORDED_TOPICS",
    "TOPICS",
    "DamagedRecordingWarning",
    "RecordedMessage",
    "Recorder",
    "RecordingDamage",
    "RecordingError",
    "Recovery",
    "describe_damage",
    "encode_json",
    "is_complete",
    "json_default",
    "read_messages",
    "recover",
    "recovered_path",
]
