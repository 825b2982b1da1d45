"""examples/python/plan_paper_task.py runs, prints the table and draws its figure (and refuses to overwrite)."""
import re
import subprocess
import sys

from conftest import SOURCE


def test_example_script(tmp_path):
    script = SOURCE / "examples" / "python" / "plan_paper_task.py"
    out = tmp_path / "v.png"
    p = subprocess.run([sys.executable, str(script), "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "gkso" in p.stdout and "physical lower bound" in p.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    again = subprocess.run([sys.executable, str(script), "--out", str(out)], capture_output=True, text=True)
    assert again.returncode == 2 and "exists" in again.stderr


def test_conveyor_pick_example(tmp_path):
    """examples/python/conveyor_pick.py tracks the moving part with online re-plans and grips it within 5 mm."""
    script = SOURCE / "examples" / "python" / "conveyor_pick.py"
    out = tmp_path / "conveyor.png"
    p = subprocess.run([sys.executable, str(script), "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    m = re.search(r"(\d+) re-plans .* gripped at ([\d.]+) s with the tool ([\d.]+) mm from the part", p.stdout)
    assert m, p.stdout
    assert int(m.group(1)) >= 2  # the target moved while the arm did
    assert float(m.group(3)) < 5.0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
