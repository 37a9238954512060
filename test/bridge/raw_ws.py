"""RFC 6455 rules checked with raw sockets against a running bridge (Python stdlib only):
bad handshakes, a foreign Origin, unmasked frames, oversized declared lengths, fragments with
control frames between them, bad UTF-8, pings, close codes and the client cap.
Usage: raw_ws.py PORT MAX_CLIENTS. Exits non-zero on the first failed check."""
import base64
import hashlib
import json
import os
import socket
import struct
import sys
import time

import checks
from checks import check

PORT = int(sys.argv[1])
MAXC = int(sys.argv[2])


def conn():
    s = socket.create_connection(("127.0.0.1", PORT), timeout=5)
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return s


def head(s):
    data = b""
    while b"\r\n\r\n" not in data:
        c = s.recv(4096)
        if not c:
            break
        data += c
    return data.decode("latin-1")


def request(origin=None, version="13", key=None, upgrade="websocket", extra=""):
    key = key or base64.b64encode(os.urandom(16)).decode()
    r = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: %s\r\nConnection: keep-alive, Upgrade\r\n" \
        "Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: %s\r\n" % (upgrade, key, version)
    if origin:
        r += "Origin: %s\r\n" % origin
    return (r + extra + "\r\n").encode(), key


def upgrade(origin=None):
    s = conn()
    req, key = request(origin)
    s.sendall(req)
    h = head(s)
    acc = base64.b64encode(hashlib.sha1((key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11").encode()).digest()).decode()
    return s, h, acc


def frame(opcode, payload=b"", fin=True, mask=True, rsv=0, length=None):
    n = len(payload) if length is None else length
    b0 = (0x80 if fin else 0) | rsv | opcode
    if n < 126:
        h = struct.pack("!BB", b0, (0x80 if mask else 0) | n)
    elif n < 65536:
        h = struct.pack("!BBH", b0, (0x80 if mask else 0) | 126, n)
    else:
        h = struct.pack("!BBQ", b0, (0x80 if mask else 0) | 127, n)
    if not mask:
        return h + payload
    k = os.urandom(4)
    return h + k + bytes(c ^ k[i % 4] for i, c in enumerate(payload))


def recv_exact(s, n):
    d = b""
    while len(d) < n:
        c = s.recv(n - len(d))
        if not c:
            raise EOFError
        d += c
    return d


def read_frame(s):
    b0, b1 = recv_exact(s, 2)
    n = b1 & 0x7F
    if n == 126:
        n = struct.unpack("!H", recv_exact(s, 2))[0]
    elif n == 127:
        n = struct.unpack("!Q", recv_exact(s, 8))[0]
    check(not (b1 & 0x80), "server frames are unmasked")
    return b0 & 0x0F, b0 >> 7, recv_exact(s, n)


def expect_close(s, code, what):
    """reads frames until a close; its code must be `code`; then the server closes TCP"""
    for _ in range(100):
        op, fin, p = read_frame(s)
        if op == 8:
            got = struct.unpack("!H", p[:2])[0] if len(p) >= 2 else None
            check(got == code, "%s: close %s (got %s)" % (what, code, got))
            s.settimeout(3)
            try:
                rest = s.recv(100)
            except socket.timeout:
                rest = b"timeout"
            check(rest == b"", "%s: TCP closed after the close frame" % what)
            s.close()
            return
    check(False, what + ": no close frame")


def call(s, service, args=None, cid="c"):
    s.sendall(frame(1, json.dumps({"op": "call_service", "id": cid, "service": service, "args": args or {}}).encode()))
    for _ in range(200):
        op, fin, p = read_frame(s)
        if op == 1:
            m = json.loads(p)
            if m.get("op") == "service_response" and m.get("id") == cid:
                return m


# ---- handshake ----
s, h, acc = upgrade()
check(h.startswith("HTTP/1.1 101 ") and ("Sec-WebSocket-Accept: " + acc) in h, "101 with the right accept key")
check("Sec-WebSocket-Extensions" not in h and "Sec-WebSocket-Protocol" not in h, "no extension or subprotocol selected")
s.close()

s = conn()
s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n")
check(head(s).startswith("HTTP/1.1 426 "), "plain GET: 426")
s.close()
s = conn()
req, _ = request(version="8")
s.sendall(req)
h = head(s)
check(h.startswith("HTTP/1.1 426 ") and "Sec-WebSocket-Version: 13" in h, "version 8: 426 naming 13")
s.close()
s = conn()
req, _ = request(key="c2hvcnQ=")
s.sendall(req)
check(head(s).startswith("HTTP/1.1 400 "), "a key that is not 16 bytes: 400")
s.close()
s = conn()
s.sendall(b"POST / HTTP/1.1\r\nHost: x\r\n\r\n")
check(head(s).startswith("HTTP/1.1 405 "), "POST: 405")
s.close()
s = conn()
s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nX-Long: " + b"a" * 9000)
check(head(s).startswith("HTTP/1.1 400 "), "a request head over 8 KiB: 400")
s.close()
s, h, _ = upgrade(origin="http://evil.example")
check(h.startswith("HTTP/1.1 403 "), "a foreign Origin: 403")
s.close()
s, h, _ = upgrade(origin="http://localhost:8080")
check(h.startswith("HTTP/1.1 101 "), "a loopback Origin: 101")
s.close()
s, h, _ = upgrade(origin="https://app.foxglove.dev")
check(h.startswith("HTTP/1.1 101 "), "an --allow-origin Origin: 101")
s.close()
# the same origin (RFC 6454): scheme and host ignoring case, the port; nothing more, nothing less
for origin, want in (("HTTPS://App.Foxglove.DEV", "101"), ("https://app.foxglove.dev:443", "101"),
                     ("https://app.foxglove.dev.evil.com", "403"), ("https://app.foxglove.dev:8443", "403"),
                     ("http://app.foxglove.dev", "403"), ("https://app.foxglove.dev:000443", "403"),
                     ("https://user@app.foxglove.dev", "403"), ("https://app.foxglove.dev/", "403"),
                     ("http://localhost:123456", "403"), ("http://localhost@evil.example", "403")):
    s, h, _ = upgrade(origin=origin)
    check(h.startswith("HTTP/1.1 %s " % want), "Origin %s: %s" % (origin, want))
    s.close()

# ---- frames ----
s, h, _ = upgrade()
s.sendall(frame(9, b"hello"))
op, fin, p = read_frame(s)
check(op == 10 and p == b"hello", "ping answered by a pong with the same payload")
s.sendall(frame(10, b"unsolicited"))
m = call(s, "/rosapi/nodes")
check(m["result"] and m["values"]["nodes"] == ["/tentou_sim"], "an unsolicited pong is ignored")
# fragments with a ping in between
msg = json.dumps({"op": "call_service", "id": 42, "service": "rosapi/get_time"}).encode()
s.sendall(frame(1, msg[:10], fin=False) + frame(9, b"mid") + frame(0, msg[10:20], fin=False) + frame(0, msg[20:]))
op, fin, p = read_frame(s)
check(op == 10 and p == b"mid", "a ping between fragments is answered at once")
op, fin, p = read_frame(s)
m = json.loads(p)
check(op == 1 and m["id"] == 42 and m["service"] == "rosapi/get_time" and "secs" in m["values"]["time"],
      "a fragmented message is reassembled; the int id and the spelling are echoed")
# bad JSON and unknown ops leave the connection open
s.sendall(frame(1, b"{oops") + frame(1, b'{"op":"nope"}') + frame(1, b"[1,2]"))
check(call(s, "/rosapi/nodes")["result"], "bad JSON and unknown ops keep the connection")
s.sendall(frame(1, json.dumps({"op": "set_level", "level": "error"}).encode()) + frame(1, b"{oops"))
op, fin, p = read_frame(s)
check(op == 1 and json.loads(p)["op"] == "status" and json.loads(p)["level"] == "error", "status after set_level")
# a binary frame is ignored
s.sendall(frame(2, b"\x00\x01"))
check(call(s, "/rosapi/nodes")["result"], "a binary message is ignored")
# close handshake: our code echoed
s.sendall(frame(8, struct.pack("!H", 1000) + b"bye"))
expect_close(s, 1000, "client close")

cases = [
    ("unmasked frame", frame(1, b'{"op":"x"}', mask=False), 1002),
    ("RSV1 without extension", frame(1, b"{}", rsv=0x40), 1002),
    ("reserved opcode 3", frame(3, b"x"), 1002),
    ("reserved control opcode 0xB", frame(0xB, b""), 1002),
    ("continuation without a start", frame(0, b"x"), 1002),
    ("new message inside a fragmented one", frame(1, b"a", fin=False) + frame(1, b"b"), 1002),
    ("fragmented ping", frame(9, b"x", fin=False), 1002),
    ("ping of 126 bytes", frame(9, b"x" * 126), 1002),
    ("bad UTF-8 (surrogate)", frame(1, b"\xed\xa0\x80"), 1007),
    ("bad UTF-8 (overlong)", frame(1, b"\xc0\xaf"), 1007),
    ("bad UTF-8 split over fragments", frame(1, b"\xce", fin=False) + frame(0, b"\x41"), 1007),
    ("declared length 2^40 (no payload sent)", frame(2, b"", length=1 << 40)[:10] + b"\0\0\0\0", 1009),
    ("declared length just above 1 MiB", frame(1, b"", length=(1 << 20) + 1)[:10] + b"\0\0\0\0", 1009),
    ("close with a one-byte payload", frame(8, b"\x03"), 1002),
    ("close with code 1005", frame(8, struct.pack("!H", 1005)), 1002),
]
for what, data, code in cases:
    s, h, _ = upgrade()
    check(h.startswith("HTTP/1.1 101 "), what + ": upgraded")
    t0 = time.time()
    s.sendall(data)
    expect_close(s, code, what)
    check(time.time() - t0 < 3, what + ": answered at once")

# a message of exactly 1 MiB is accepted (and, not being JSON, ignored)
s, h, _ = upgrade()
s.sendall(frame(1, b" " * (1 << 20)))
check(call(s, "/rosapi/nodes")["result"], "a 1 MiB message is within the bound")
s.close()

# ---- the client cap ----
held = []
for i in range(MAXC):
    c, h, _ = upgrade()
    check(h.startswith("HTTP/1.1 101 "), "client %d of %d accepted" % (i + 1, MAXC))
    held.append(c)
c, h, _ = upgrade()
check(h.startswith("HTTP/1.1 503 "), "one client too many: 503 before the upgrade")
c.close()
held.pop().close()
time.sleep(0.3)
c, h, _ = upgrade()
check(h.startswith("HTTP/1.1 101 "), "a slot freed by a vanished client (no close frame) is reused")
c.close()
for c in held:
    c.close()
# the server is still healthy, once it has seen the closed clients go (within a deadline)
deadline = time.time() + 5.0
while True:
    s, h, _ = upgrade()
    if h.startswith("HTTP/1.1 101 ") or time.time() > deadline:
        break
    s.close()
    time.sleep(0.05)
check(h.startswith("HTTP/1.1 101 "), "the closed clients' slots are free again")
check(call(s, "/rosapi/topics")["result"], "the server still answers")
s.close()
print("raw RFC 6455: %d checks passed" % checks.passed)
