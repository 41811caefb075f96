"""The rowsim co-simulation wire protocol, version 1, controller side.

Standard library only. docs/cosim-protocol.md is the normative description;
this module is what a controller needs of it: read HELLO, SCAN and GOODBYE
frames, write WELCOME, COMMAND, GOODBYE and ERROR frames.

Every message is a frame: u32 length | u8 type | payload (length - 1 bytes).
Integers are little-endian; doubles are IEEE 754 binary64 little-endian and
cross the wire bit for bit (struct's '<d').
"""

import struct

PROTOCOL_VERSION = 1
MAGIC = b"RGCS"
MAX_FRAME_BYTES = 64 << 20  # a length beyond this is garbage, not a message

HELLO = ord("H")    # simulator -> controller: version, geometry, configuration
WELCOME = ord("W")  # controller -> simulator: version, the controller's name
SCAN = ord("S")     # simulator -> controller: one mirror face
COMMAND = ord("C")  # controller -> simulator: the valve command for that face
GOODBYE = ord("G")  # both ways: the end of the session
ERROR = ord("E")    # controller -> simulator: a text, instead of any answer
MESSAGE_NAMES = {HELLO: "hello", WELCOME: "welcome", SCAN: "scan", COMMAND: "command",
                 GOODBYE: "goodbye", ERROR: "error"}

_HEADER = struct.Struct("<IB")
# magic, version, mirror_faces, 9 doubles (speed, inradius, face period,
# sample rate, half angle, range min, range max, mount height, reply timeout),
# config byte count
_HELLO = struct.Struct("<4sII9dI")
_HELLO_FIELDS = ("mirror_speed_rad_s", "mirror_inradius_m", "face_period_s", "sample_rate_hz",
                 "scan_half_angle_rad", "range_min_m", "range_max_m", "mount_height_m",
                 "reply_timeout_s")
_SCAN_HEAD = struct.Struct("<QIdI")  # sequence, face, t_s, sample count
_SAMPLE = struct.Struct("<dddi")     # t_s, angle_rad, range_m, valid
_COMMAND = struct.Struct("<Qddi")    # sequence, voltage_v, target_y_m, target_found
_GOODBYE = struct.Struct("<Q")       # faces


class ProtocolError(Exception):
    """A frame or message that breaks the protocol."""


class Hello:
    """The handshake: version, the mirror's geometry and timing, the configuration."""

    def __init__(self, payload):
        if len(payload) < _HELLO.size:
            raise ProtocolError("hello: %d bytes, at least %d expected" % (len(payload), _HELLO.size))
        fields = _HELLO.unpack_from(payload)
        magic, self.protocol_version, self.mirror_faces = fields[:3]
        if magic != MAGIC:
            raise ProtocolError("hello: the magic is not 'RGCS': not a rowsim peer")
        if self.protocol_version != PROTOCOL_VERSION:
            raise ProtocolError("hello: protocol version %d is not supported; this side speaks "
                                "version %d" % (self.protocol_version, PROTOCOL_VERSION))
        for name, value in zip(_HELLO_FIELDS, fields[3:12]):
            setattr(self, name, value)
        config_bytes = fields[12]
        if len(payload) != _HELLO.size + config_bytes:
            raise ProtocolError("hello: the configuration string's length does not fit the payload")
        self.config = payload[_HELLO.size:].decode("utf-8")


class Scan:
    """One mirror face: its sequence number, face index, time and samples."""

    def __init__(self, payload):
        if len(payload) < _SCAN_HEAD.size:
            raise ProtocolError("scan: %d bytes, at least %d expected" % (len(payload), _SCAN_HEAD.size))
        self.sequence, self.face, self.t_s, count = _SCAN_HEAD.unpack_from(payload)
        body = memoryview(payload)[_SCAN_HEAD.size:]
        if len(body) != count * _SAMPLE.size:
            raise ProtocolError("scan: %d samples announced but %d bytes follow" % (count, len(body)))
        # (t_s, angle_rad, range_m, valid) tuples, as rg_sample carries them
        self.samples = list(_SAMPLE.iter_unpack(body))


def frame(message_type, payload=b""):
    """The bytes of one frame."""
    return _HEADER.pack(len(payload) + 1, message_type) + payload


def welcome(name):
    encoded = name.encode("utf-8")
    return frame(WELCOME, MAGIC + struct.pack("<II", PROTOCOL_VERSION, len(encoded)) + encoded)


def command(sequence, voltage_v, target_y_m, target_found):
    return frame(COMMAND, _COMMAND.pack(sequence, voltage_v, target_y_m, 1 if target_found else 0))


def goodbye(faces):
    return frame(GOODBYE, _GOODBYE.pack(faces))


def error(text):
    encoded = text.encode("utf-8")
    return frame(ERROR, struct.pack("<I", len(encoded)) + encoded)


def goodbye_faces(payload):
    if len(payload) != _GOODBYE.size:
        raise ProtocolError("goodbye: %d bytes, %d expected" % (len(payload), _GOODBYE.size))
    return _GOODBYE.unpack(payload)[0]


def read_frame(stream):
    """The next (type, payload) from a binary stream, or None at its end
    between frames. Raises ProtocolError for a bad header or an end inside
    a frame."""
    header = stream.read(_HEADER.size)
    if not header:
        return None
    if len(header) < _HEADER.size:
        raise ProtocolError("the stream ended inside a frame's header")
    length, message_type = _HEADER.unpack(header)
    if length == 0 or length > MAX_FRAME_BYTES:
        raise ProtocolError("a frame length of %d bytes is not a protocol message" % length)
    if message_type not in MESSAGE_NAMES:
        raise ProtocolError("unknown message type 0x%02x" % message_type)
    payload = stream.read(length - 1)
    if len(payload) < length - 1:
        raise ProtocolError("the stream ended inside a %s message" % MESSAGE_NAMES[message_type])
    return message_type, payload
