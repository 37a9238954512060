"""examples/fall_plot.py runs and draws the head height of the falls it reports."""
import os
import subprocess
import sys

import tentou
from conftest import ROOT, SCENARIO


def test_fall_plot(tmp_path):
    out = tmp_path / "head.png"
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "fall_plot.py"), "-o", str(out)],
                       capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10000
    d = tentou.fall(SCENARIO).report["damage"]
    assert f"elderly-65-85: D = {d:.1f}," in r.stdout
    bad = subprocess.run([sys.executable, str(ROOT / "examples" / "fall_plot.py"),
                          str(tmp_path / "none.yaml"), "-o", str(out)], capture_output=True, text=True)
    assert bad.returncode == 1 and "none.yaml: error: cannot open" in bad.stderr
