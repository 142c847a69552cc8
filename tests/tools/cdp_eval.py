#!/usr/bin/env python3
"""Evaluates a JavaScript expression in the page of a headless chromium started with
--remote-debugging-port=PORT, through the DevTools protocol (a minimal WebSocket client, standard
library only). cdp_eval.py PORT EXPR [--until JS_CONDITION] [--timeout S]: with --until, evaluates
the condition every 0.3 s until it is true (exit 1 at the timeout), then prints EXPR's value."""
import argparse
import base64
import json
import os
import socket
import struct
import sys
import time
import urllib.request


def page_socket(port, deadline):
    while True:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=2) as r:
                pages = [t for t in json.load(r) if t.get("type") == "page"]
            if pages:
                return pages[0]["webSocketDebuggerUrl"]
        except OSError:
            pass
        if time.time() > deadline:
            sys.exit("cdp_eval.py: no page on the DevTools port")
        time.sleep(0.3)


class WebSocket:
    def __init__(self, url):
        rest = url.split("://", 1)[1]
        hostport, path = rest.split("/", 1)
        host, port = hostport.split(":")
        self.sock = socket.create_connection((host, int(port)), timeout=10)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET /{path} HTTP/1.1\r\nHost: {hostport}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            head += self.sock.recv(1)
        if b" 101 " not in head.split(b"\r\n")[0]:
            sys.exit("cdp_eval.py: the DevTools WebSocket refused the handshake")

    def send(self, text):
        data = text.encode()
        mask = os.urandom(4)
        n = len(data)
        head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack(">H", n)
                                if n < 65536 else bytes([0x80 | 127]) + struct.pack(">Q", n))
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def exact(self, n):
        buf = b""
        while len(buf) < n:
            chunk = self.sock.recv(n - len(buf))
            if not chunk:
                sys.exit("cdp_eval.py: the DevTools WebSocket closed")
            buf += chunk
        return buf

    def recv(self):
        message = b""
        while True:
            b0, b1 = self.exact(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self.exact(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self.exact(8))[0]
            message += self.exact(n)
            if b0 & 0x80:
                return message.decode()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("port", type=int)
    ap.add_argument("expr")
    ap.add_argument("--until", default="true")
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    deadline = time.time() + a.timeout
    ws = WebSocket(page_socket(a.port, deadline))
    ids = iter(range(1, 1 << 30))

    def evaluate(expr):
        i = next(ids)
        ws.send(json.dumps({"id": i, "method": "Runtime.evaluate",
                            "params": {"expression": expr, "returnByValue": True}}))
        while True:
            reply = json.loads(ws.recv())
            if reply.get("id") == i:
                return reply.get("result", {}).get("result", {}).get("value")

    while not evaluate(f"Boolean({a.until})"):
        if time.time() > deadline:
            print(evaluate(a.expr))
            sys.exit(f"cdp_eval.py: {a.until} still false after {a.timeout} s")
        time.sleep(0.3)
    print(evaluate(a.expr))


main()
