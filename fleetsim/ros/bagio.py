"""Opening bags: :class:`BagWriter` for the three formats, :class:`BagReader` for any bag.

Formats: ``ros2-sqlite3`` and ``ros2-mcap`` (a rosbag2 directory, version 9 metadata) and
``ros1`` (a ``.bag`` file). Both refuse to overwrite an existing path. The bag time of a
message is its header stamp. Reading goes through ``rosbags``' ``AnyReader`` (type
definitions from the bag itself, or the ROS 2 humble store for bags without them).
"""
from __future__ import annotations

from pathlib import Path

from fleetsim.core.errors import OutputExists, UnknownName, UsageError
from fleetsim.ros.msgs import BagError, Messages, require_rosbags, to_ns, typestore

FORMATS = ("ros2-sqlite3", "ros2-mcap", "ros1")


class BagWriter:
    """Write messages of :class:`~fleetsim.ros.msgs.Messages` into a new bag (a context
    manager). ``latched`` topics (``/tf_static``) get transient-local QoS (ROS 2) or the
    latching flag (ROS 1), so players deliver them to late subscribers."""

    def __init__(self, path: str | Path, fmt: str):
        if fmt not in FORMATS:
            raise UnknownName(f"unknown bag format {fmt!r}; formats: {', '.join(FORMATS)}")
        self.path = Path(path)
        if self.path.exists():
            raise OutputExists(f"{self.path}: exists already (bags are never overwritten)")
        if fmt == "ros1" and self.path.suffix != ".bag":
            raise UsageError(f"{self.path}: a ROS 1 bag must end in .bag")
        require_rosbags()
        self.fmt = fmt
        self.messages = Messages(ros1=fmt == "ros1")
        if fmt == "ros1":
            from rosbags.rosbag1 import Writer
            self._writer = Writer(self.path)
        else:
            from rosbags.rosbag2 import StoragePlugin, Writer
            plugin = StoragePlugin.MCAP if fmt == "ros2-mcap" else StoragePlugin.SQLITE3
            self._writer = Writer(self.path, version=9, storage_plugin=plugin)
        self._connections: dict[str, tuple[object, str]] = {}

    def __enter__(self) -> "BagWriter":
        self._writer.open()
        return self

    def __exit__(self, *exc) -> None:
        self._writer.close()

    def add_topic(self, topic: str, msgtype: str, latched: bool = False) -> None:
        store = self.messages.store
        if self.fmt == "ros1":
            conn = self._writer.add_connection(topic, msgtype, typestore=store, latching=int(latched))
        else:
            qos = [_latched_qos()] if latched else []
            conn = self._writer.add_connection(topic, msgtype, typestore=store, offered_qos_profiles=qos)
        self._connections[topic] = (conn, msgtype)

    def write(self, topic: str, t: float, msg) -> None:
        conn, msgtype = self._connections[topic]
        self._writer.write(conn, to_ns(t), self.messages.serialize(msg, msgtype))


def _latched_qos():
    from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness, QosReliability,
                                    QosTime)
    zero = QosTime(0, 0)
    return Qos(QosHistory.KEEP_LAST, 1, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL, zero, zero,
               QosLiveliness.AUTOMATIC, zero, False)


class BagReader:
    """A bag opened for reading (a context manager): ``topics`` maps topic -> message type."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        if not self.path.exists():
            raise BagError(f"{self.path}: no such bag")
        require_rosbags()
        from rosbags.highlevel import AnyReader, AnyReaderError
        self._errors = (AnyReaderError,)
        try:
            self._reader = AnyReader([self.path], default_typestore=typestore(ros1=False))
        except AnyReaderError as err:
            raise BagError(f"{self.path}: cannot open bag: {err}") from None

    def __enter__(self) -> "BagReader":
        try:
            self._reader.open()
        except self._errors as err:
            raise BagError(f"{self.path}: cannot open bag: {err}") from None
        self.topics = {c.topic: c.msgtype for c in self._reader.connections}
        return self

    def __exit__(self, *exc) -> None:
        self._reader.close()

    def require(self, topic: str, msgtypes: tuple[str, ...]) -> str:
        """The type of ``topic``; BagError if the bag lacks it or it has another type."""
        if topic not in self.topics:
            raise BagError(f"{self.path}: no topic {topic!r}; the bag has: {', '.join(sorted(self.topics)) or 'none'}")
        if self.topics[topic] not in msgtypes:
            raise BagError(f"{self.path}: topic {topic!r} has message type {self.topics[topic]!r}; "
                           f"expected {' or '.join(msgtypes)}")
        return self.topics[topic]

    def messages(self, topic: str) -> list:
        """Every message of ``topic`` in bag-time order, deserialised."""
        conns = [c for c in self._reader.connections if c.topic == topic]
        out = []
        for conn, t, raw in self._reader.messages(connections=conns):
            try:
                out.append(self._reader.deserialize(raw, conn.msgtype))
            except self._errors as err:
                raise BagError(f"{self.path}: topic {topic!r}: cannot decode a {conn.msgtype} message at bag "
                               f"time {t * 1e-9:.9f}: {err}") from None
        return out
