#!/usr/bin/env python3
"""A small robot for `reconcile serve --robot rosbridge`, over the rosbridge v2 protocol.

It keeps a world model (`reconcile-world/1`), publishes it on /reconcile/world_model, and
listens on /reconcile/change for the server's `reconcile-change/1` messages: each one is
logged, applied to its own model (the server's `world` is taken as the robot's belief), and
acknowledged in the next report (`acknowledged_change`), so that the server knows the robot's
later reports are fresh evidence (docs/CONTRACT.md section 5.7). Suggested movements on
/reconcile/base_move are logged.

Only the Python standard library is used (a minimal WebSocket client and server, RFC 6455).

Two ways to run it:

    # next to a real rosbridge_server (ROS 1 or 2): connect to it as a client
    python3 examples/rosbridge_robot.py --connect ws://robot.local:9090 --world world.json

    # without ROS: be the rosbridge endpoint that reconcile connects to
    python3 examples/rosbridge_robot.py --listen 9090 --world world.json
    reconcile serve --scene assets/scenes/kitchen.json --robot rosbridge --rosbridge-url ws://127.0.0.1:9090

`world.json` is a `reconcile-world/1` document (contract section 5.7); without `--world` the
robot starts from the first model the server sends it. Type a literal to toggle it, e.g.
`(open microwave$5)`, and the robot reports the change as a fresh observation.
"""

import argparse
import base64
import hashlib
import json
import os
import socket
import struct
import sys
import threading
import time
from urllib.parse import urlparse

WORLD_TOPIC = "/reconcile/world_model"
CHANGE_TOPIC = "/reconcile/change"
MOVE_TOPIC = "/reconcile/base_move"
GUID = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"


class WebSocket:
    """One WebSocket connection: text frames only, as rosbridge's JSON needs."""

    def __init__(self, sock, client):
        self.sock = sock
        self.client = client  # a client masks what it sends
        self.lock = threading.Lock()

    @staticmethod
    def connect(url):
        parts = urlparse(url)
        sock = socket.create_connection((parts.hostname, parts.port or 80))
        key = base64.b64encode(os.urandom(16)).decode()
        request = (
            f"GET {parts.path or '/'} HTTP/1.1\r\nHost: {parts.hostname}:{parts.port or 80}\r\n"
            "Upgrade: websocket\r\nConnection: Upgrade\r\n"
            f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n"
        )
        sock.sendall(request.encode())
        response = _read_headers(sock)
        if " 101 " not in response.split("\r\n", 1)[0]:
            raise ConnectionError(f"the WebSocket handshake was refused: {response.splitlines()[0]}")
        return WebSocket(sock, client=True)

    @staticmethod
    def accept(sock):
        request = _read_headers(sock)
        key = next(
            line.split(":", 1)[1].strip()
            for line in request.split("\r\n")
            if line.lower().startswith("sec-websocket-key:")
        )
        accept = base64.b64encode(hashlib.sha1((key + GUID).encode()).digest()).decode()
        sock.sendall(
            (
                "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                f"Sec-WebSocket-Accept: {accept}\r\n\r\n"
            ).encode()
        )
        return WebSocket(sock, client=False)

    def send(self, text):
        payload = text.encode()
        header = bytearray([0x81])
        mask_bit = 0x80 if self.client else 0
        if len(payload) < 126:
            header.append(mask_bit | len(payload))
        elif len(payload) < 1 << 16:
            header.append(mask_bit | 126)
            header += struct.pack(">H", len(payload))
        else:
            header.append(mask_bit | 127)
            header += struct.pack(">Q", len(payload))
        if self.client:
            mask = os.urandom(4)
            header += mask
            payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        with self.lock:
            self.sock.sendall(bytes(header) + payload)

    def receive(self):
        """The next text message, or None when the connection ends."""
        message = b""
        while True:
            head = _read_exactly(self.sock, 2)
            if head is None:
                return None
            opcode, length = head[0] & 0x0F, head[1] & 0x7F
            if length == 126:
                length = struct.unpack(">H", _read_exactly(self.sock, 2))[0]
            elif length == 127:
                length = struct.unpack(">Q", _read_exactly(self.sock, 8))[0]
            mask = _read_exactly(self.sock, 4) if head[1] & 0x80 else None
            payload = _read_exactly(self.sock, length) if length else b""
            if payload is None:
                return None
            if mask:
                payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
            if opcode == 0x8:  # close
                return None
            if opcode == 0x9:  # ping: answer pong
                with self.lock:
                    self.sock.sendall(bytes([0x8A, len(payload)]) + payload)
                continue
            if opcode in (0x1, 0x0):
                message += payload
                if head[0] & 0x80:
                    return message.decode()


def _read_exactly(sock, n):
    data = b""
    while len(data) < n:
        chunk = sock.recv(n - len(data))
        if not chunk:
            return None
        data += chunk
    return data


def _read_headers(sock):
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = sock.recv(1)
        if not chunk:
            raise ConnectionError("the connection closed during the handshake")
        data += chunk
    return data.decode("latin-1")


class Robot:
    """The robot's own world model, and what it does with the server's messages."""

    def __init__(self, world, connected_as_client):
        self.world = world  # a reconcile-world/1 document, or None until the server sends one
        self.acknowledged = None
        self.as_client = connected_as_client
        self.lock = threading.Lock()

    def hello(self, ws):
        """As a rosbridge client: advertise what we publish, subscribe to what the server sends."""
        if self.as_client:
            ws.send(json.dumps({"op": "advertise", "topic": WORLD_TOPIC, "type": "std_msgs/String"}))
            ws.send(json.dumps({"op": "subscribe", "topic": CHANGE_TOPIC, "type": "std_msgs/String"}))
            ws.send(json.dumps({"op": "subscribe", "topic": MOVE_TOPIC, "type": "geometry_msgs/Pose2D"}))

    def report(self, ws):
        with self.lock:
            if self.world is None:
                return
            document = dict(self.world, format="reconcile-world/1")
            if self.acknowledged is not None:
                document["acknowledged_change"] = self.acknowledged
        message = {"op": "publish", "topic": WORLD_TOPIC, "msg": {"data": json.dumps(document)}}
        ws.send(json.dumps(message))

    def handle(self, ws, text):
        message = json.loads(text)
        op, topic = message.get("op"), message.get("topic")
        if op != "publish":
            print(f"server: {op} {topic}", flush=True)
            return
        if topic == CHANGE_TOPIC:
            change = json.loads(message["msg"]["data"])
            if change.get("format") != "reconcile-change/1":
                print("ignored a change message of another format", flush=True)
                return
            entry = change.get("change")
            if entry is None:
                print(f"the server's model is at version {change['model_version']}", flush=True)
            else:
                ops = ", ".join(f"{c['op']} {c['literal']}" for c in entry["state_changes"])
                print(f"change #{entry['id']} ({entry['kind']} by {entry['who']}): {ops or 'no literal'}", flush=True)
                for conflict in entry.get("conflicts", []):
                    print(f"  overrode correction #{conflict['correction']} of {conflict['subject']}", flush=True)
            with self.lock:
                world = change["world"]
                self.world = {"instances": world["instances"], "state": world["state"]}
                self.acknowledged = change["model_version"]
            self.report(ws)
        elif topic == MOVE_TOPIC:
            msg = message["msg"]
            print(f"suggested movement: x {msg['x']} m, y {msg['y']} m, theta {msg['theta']} rad", flush=True)

    def toggle(self, literal):
        """The robot observes that `literal` changed (typed at the terminal)."""
        with self.lock:
            if self.world is None:
                print("no world model yet", flush=True)
                return
            state = self.world["state"]
            if literal in state:
                state.remove(literal)
            else:
                state.append(literal)


def run(ws, robot, period):
    robot.hello(ws)
    robot.report(ws)

    def reports():
        while True:
            time.sleep(period)
            try:
                robot.report(ws)
            except OSError:
                return

    threading.Thread(target=reports, daemon=True).start()
    while True:
        text = ws.receive()
        if text is None:
            print("the connection ended", flush=True)
            return
        robot.handle(ws, text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--connect", metavar="URL", help="a rosbridge server to connect to, ws://host:9090")
    where.add_argument("--listen", metavar="PORT", type=int, help="be the rosbridge endpoint on this port")
    parser.add_argument("--world", metavar="FILE", help="the robot's first world model (reconcile-world/1)")
    parser.add_argument("--period", type=float, default=2.0, help="seconds between reports (default 2)")
    args = parser.parse_args()
    world = None
    if args.world:
        with open(args.world, encoding="utf-8") as file:
            document = json.load(file)
        world = {"instances": document["instances"], "state": document["state"]}
    robot = Robot(world, connected_as_client=bool(args.connect))

    def terminal(ws_holder):
        for line in sys.stdin:
            literal = line.strip()
            if literal:
                robot.toggle(literal)
                if ws_holder:
                    robot.report(ws_holder[-1])

    holder = []
    threading.Thread(target=terminal, args=(holder,), daemon=True).start()
    if args.connect:
        ws = WebSocket.connect(args.connect)
        holder.append(ws)
        run(ws, robot, args.period)
    else:
        server = socket.create_server(("127.0.0.1", args.listen))
        print(f"waiting for reconcile on ws://127.0.0.1:{args.listen}", flush=True)
        while True:
            sock, _ = server.accept()
            ws = WebSocket.accept(sock)
            holder.append(ws)
            print("reconcile connected", flush=True)
            try:
                run(ws, robot, args.period)
            except OSError as error:
                print(f"the connection failed: {error}", flush=True)


if __name__ == "__main__":
    main()
