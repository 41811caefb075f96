#!/usr/bin/env python3
"""The rowguide reference controller as a rowsim co-simulation client.

    rowsim run --controller "exec:python3 controller/clients/python/rowguide_client.py"
    python3 controller/clients/python/rowguide_client.py --listen 127.0.0.1:5555 &
    rowsim run --controller connect:127.0.0.1:5555

Without options it speaks the protocol (docs/cosim-protocol.md) on stdin and
stdout; with --listen HOST:PORT it accepts one simulator on TCP (port 0: any
free port), prints "listening on HOST:PORT" on stdout and serves it. Messages
for people go to stderr. Standard library only.
"""

import argparse
import platform
import socket
import sys

import cosim_protocol as protocol
from rowguide_reference import ConfigError, Controller, parse_config

NAME = "rowguide reference controller (Python %s)" % platform.python_version()


def serve(read_stream, write):
    """One session: handshake, a command per scan, goodbye. Returns the exit status."""
    try:
        message = protocol.read_frame(read_stream)
        if message is None:
            return 0
        message_type, payload = message
        if message_type != protocol.HELLO:
            write(protocol.error("expected a hello message, got %s"
                                 % protocol.MESSAGE_NAMES[message_type]))
            return 1
        hello = protocol.Hello(payload)
        try:
            controller = Controller(parse_config(hello.config))
        except ConfigError as refusal:
            write(protocol.error("the controller refused its configuration '%s': %s"
                                 % (hello.config, refusal)))
            return 1
        write(protocol.welcome(NAME))
        answered = 0
        while True:
            message = protocol.read_frame(read_stream)
            if message is None:
                return 0  # the simulator went away; nothing to tell it
            message_type, payload = message
            if message_type == protocol.GOODBYE:
                protocol.goodbye_faces(payload)
                write(protocol.goodbye(answered))
                return 0
            if message_type != protocol.SCAN:
                write(protocol.error("expected a scan or goodbye message, got %s"
                                     % protocol.MESSAGE_NAMES[message_type]))
                return 1
            scan = protocol.Scan(payload)
            voltage_v, target_y_m, found = controller.step(scan.samples)
            write(protocol.command(scan.sequence, voltage_v, target_y_m, found))
            answered += 1
    except protocol.ProtocolError as broken:
        write(protocol.error(str(broken)))
        return 1


def serve_stdio():
    read_stream = sys.stdin.buffer
    out = sys.stdout.buffer
    # The protocol owns stdout; anything printed goes to stderr instead.
    sys.stdout = sys.stderr

    def write(data):
        out.write(data)
        out.flush()

    return serve(read_stream, write)


def serve_tcp(address):
    host, _, port = address.rpartition(":")
    listener = socket.create_server((host.strip("[]"), int(port)),
                                    family=socket.AF_INET6 if ":" in host else socket.AF_INET)
    with listener:
        bound = listener.getsockname()
        print("listening on %s:%d" % (host, bound[1]), flush=True)
        connection, _ = listener.accept()
    with connection:
        connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        read_stream = connection.makefile("rb")
        return serve(read_stream, connection.sendall)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--listen", metavar="HOST:PORT",
                        help="accept one simulator on TCP instead of using stdin/stdout")
    arguments = parser.parse_args()
    try:
        return serve_tcp(arguments.listen) if arguments.listen else serve_stdio()
    except (BrokenPipeError, ConnectionResetError, KeyboardInterrupt):
        return 0  # the simulator ended the session its own way


if __name__ == "__main__":
    sys.exit(main())
