"""examples/python/plan_paper_task.py runs, prints the table and draws its figure (and refuses to overwrite)."""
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
