"""Bridge throughput and latency: /joint_states messages per second reaching 1, 4 and 8
subscribers when the server publishes at 1 kHz, and the round-trip time of a one-step /sim/step
call in lockstep. Raw WebSocket clients from the standard library, so the numbers measure the
server rather than a client library. Needs $B/bin/tentou (run by bench/run.sh)."""
import base64
import json
import os
import select
import socket
import struct
import subprocess
import sys
import time

B = os.environ.get("B", "build")
EXE = os.path.join(B, "bin", "tentou")
BODY = "models/humanoid.yaml"


def start(*args):
    p = subprocess.Popen([EXE, "bridge", BODY, "--port", "0", "--bind", "127.0.0.1"] + list(args),
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = p.stdout.readline()
    if "listening on" not in line:
        p.kill()
        raise RuntimeError("the bridge did not start")
    return p, int(line.split("127.0.0.1:")[1].split()[0])


def connect(port):
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall(("GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               "Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n" % key).encode())
    buf = b""
    while b"\r\n\r\n" not in buf:
        buf += s.recv(4096)
    return s, bytearray(buf.split(b"\r\n\r\n", 1)[1])


def send(s, obj):
    p = json.dumps(obj).encode()
    k = os.urandom(4)
    h = struct.pack("!BB", 0x81, 0x80 | len(p)) if len(p) < 126 else struct.pack("!BBH", 0x81, 0xFE, len(p))
    s.sendall(h + k + bytes(c ^ k[i % 4] for i, c in enumerate(p)))


def frames(buf):
    """yields complete payloads from the front of buf, removing them"""
    while len(buf) >= 2:
        n, h = buf[1] & 0x7F, 2
        if n == 126:
            if len(buf) < 4:
                return
            n, h = struct.unpack("!H", buf[2:4])[0], 4
        elif n == 127:
            if len(buf) < 10:
                return
            n, h = struct.unpack("!Q", buf[2:10])[0], 10
        if len(buf) < h + n:
            return
        p = bytes(buf[h:h + n])
        del buf[:h + n]
        yield p


def rate(nsub, seconds=2.0):
    p, port = start("--rate", "1000", "--max-clients", "8")
    try:
        clients = [connect(port) for _ in range(nsub)]
        for s, _ in clients:
            send(s, {"op": "subscribe", "topic": "/joint_states", "type": "sensor_msgs/JointState"})
        counts = [0] * nsub
        socks = {s.fileno(): i for i, (s, _) in enumerate(clients)}
        t_end = time.time() + 0.5 + seconds
        t_start = time.time() + 0.5
        while time.time() < t_end:
            r, _, _ = select.select([s for s, _ in clients], [], [], 0.05)
            for s in r:
                i = socks[s.fileno()]
                buf = clients[i][1]
                buf += s.recv(1 << 20)
                for f in frames(buf):
                    if time.time() >= t_start and b'"/joint_states"' in f[:60]:
                        counts[i] += 1
        for s, _ in clients:
            s.close()
        return min(counts) / seconds, sum(counts) / seconds
    finally:
        p.terminate()
        p.wait(5)


def lockstep_rtt(calls=300):
    p, port = start("--lockstep")
    try:
        s, buf = connect(port)
        send(s, {"op": "subscribe", "topic": "/joint_states"})
        times = []
        for k in range(calls):
            t0 = time.perf_counter()
            send(s, {"op": "call_service", "id": k, "service": "/sim/step", "args": {"steps": 1}})
            done = False
            while not done:
                buf += s.recv(1 << 20)
                for f in frames(buf):
                    if f.startswith(b'{"op":"service_response"'):
                        done = True
            times.append(time.perf_counter() - t0)
        s.close()
        times.sort()
        return times[len(times) // 2] * 1e3, times[int(len(times) * 0.99)] * 1e3
    finally:
        p.terminate()
        p.wait(5)


def main():
    if not os.path.exists(EXE):
        print("  %-24s skipped (no %s)" % ("bridge", EXE))
        return 0
    print("tentou bridge: /joint_states published at 1 kHz, raw WebSocket subscribers, 2 s each")
    for n in (1, 4, 8):
        per, total = rate(n)
        print("  %-24s %9.0f msg/s per subscriber (slowest), %.0f msg/s in all" % ("%d subscriber%s" % (n, "s" if n > 1 else ""), per, total))
    med, p99 = lockstep_rtt()
    print("  %-24s %9.3f ms median, %.3f ms p99 (step 1 + JointState + reply)" % ("lockstep round trip", med, p99))
    return 0


if __name__ == "__main__":
    sys.exit(main())
