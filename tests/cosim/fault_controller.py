#!/usr/bin/env python3
"""A co-simulation controller that misbehaves on purpose, for rowsim's fault
tests. It answers correctly (0 V, target not found) until face --at-face
(default 3), then commits --fault:

  crash         raises an exception: a traceback on stderr, exit status 1
  hang          sleeps for an hour without replying
  exit          exits with status 0 without replying
  close         closes its stdout and sleeps: the pipe ends, the process lives
  garbage       writes a line of text instead of a message
  out_of_order  answers with the next face's sequence number
  nan           commands NaN volts
  short         sends a command message 8 bytes short
  slow          sleeps 0.1 s before every reply (legal in lockstep)
  bad_version   answers the hello with protocol version 2
  refuse        answers the hello with an error message

--pid-file FILE: writes its process id there first.
"""

import argparse
import math
import os
import struct
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "controller", "clients", "python"))
import cosim_protocol as protocol  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--fault", required=True)
    parser.add_argument("--at-face", type=int, default=3)
    parser.add_argument("--pid-file")
    arguments = parser.parse_args()
    if arguments.pid_file:
        with open(arguments.pid_file, "w") as pid_file:
            pid_file.write("%d\n" % os.getpid())
    read_stream, out = sys.stdin.buffer, sys.stdout.buffer

    def write(data):
        out.write(data)
        out.flush()

    message_type, payload = protocol.read_frame(read_stream)
    protocol.Hello(payload)
    if arguments.fault == "bad_version":
        write(protocol.frame(protocol.WELCOME, protocol.MAGIC + struct.pack("<II", 2, 0)))
        time.sleep(5)
        return 0
    if arguments.fault == "refuse":
        write(protocol.error("this controller refuses every configuration"))
        return 1
    write(protocol.welcome("fault controller: " + arguments.fault))
    while True:
        message = protocol.read_frame(read_stream)
        if message is None:
            return 0
        message_type, payload = message
        if message_type == protocol.GOODBYE:
            write(protocol.goodbye(protocol.goodbye_faces(payload)))
            return 0
        scan = protocol.Scan(payload)
        fault = arguments.fault if scan.sequence == arguments.at_face else None
        if fault == "crash":
            raise RuntimeError("the fault controller crashes at face %d on purpose" % scan.sequence)
        if fault == "hang":
            time.sleep(3600)
        if fault == "exit":
            return 0
        if fault == "close":
            os.close(1)
            time.sleep(3600)
        if fault == "garbage":
            write(b"this is not a protocol message\n")
            continue
        if arguments.fault == "slow":
            time.sleep(0.1)
        sequence = scan.sequence + 1 if fault == "out_of_order" else scan.sequence
        voltage_v = math.nan if fault == "nan" else 0.0
        reply = protocol.command(sequence, voltage_v, 0.0, False)
        # short: a well-framed command whose payload lacks its last 8 bytes
        write(protocol.frame(protocol.COMMAND, reply[5:-8]) if fault == "short" else reply)


if __name__ == "__main__":
    sys.exit(main())
