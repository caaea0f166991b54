"""Output safety (reliability issue, defects 1, 2, 10, 11): for every way of naming an output
folder, nothing outside what slipbeam writes is ever changed. A sandbox of user files is
snapshotted (every path, its type, mode, size, content hash, link target, device number) before
and after each attempt; only the output folder itself may differ, and only where the rules of
``slipbeam.outdir`` allow a write."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from conftest import newmark_dict

import slipbeam
from slipbeam import outdir
from slipbeam.model import _write_atomic
from slipbeam.output import write_results

ROOT = Path(__file__).resolve().parent.parent
WRITTEN = {"tables", "results.json", "summary.json", "summary.txt", outdir.MARKER}


@pytest.fixture(scope="module")
def results() -> slipbeam.Results:
    return slipbeam.Model(newmark_dict(4)).run()


def snapshot(root: Path, skip: Path | None = None) -> dict[str, tuple]:
    """Every path under ``root`` (hidden ones too) except ``skip`` and what lies below it."""
    out: dict[str, tuple] = {}
    for dirpath, dirs, files in os.walk(root, followlinks=False):
        for name in dirs + files:
            p = Path(dirpath) / name
            if skip is not None and (p == skip or skip in p.parents):
                continue
            st = os.lstat(p)
            entry: tuple = (stat.S_IFMT(st.st_mode), stat.S_IMODE(st.st_mode), st.st_size, st.st_rdev)
            if stat.S_ISLNK(st.st_mode):
                entry += (os.readlink(p),)
            elif stat.S_ISREG(st.st_mode):
                entry += (hashlib.sha256(p.read_bytes()).hexdigest(),)
            out[str(p.relative_to(root))] = entry
    return out


@pytest.fixture
def sandbox(tmp_path: Path) -> Path:
    """A folder of user files that no output may touch: a thesis, a source tree, a model."""
    box = tmp_path / "work space"
    (box / "src").mkdir(parents=True)
    (box / "thesis.tex").write_text("\\documentclass{article}\n")
    (box / "src" / "main.c").write_text("int main(void) { return 0; }\n")
    (box / ".hidden").write_text("keep me\n")
    (box / "model.json").write_text(json.dumps(newmark_dict(4)))
    return box


def assert_refused(results, box: Path, target: str | Path, match: str, force: bool = False) -> None:
    before = snapshot(box)
    with pytest.raises(outdir.OutputFolderError, match=match):
        write_results(results, target, force=force)
    assert snapshot(box) == before


def assert_written(results, box: Path, target: Path, force: bool = False) -> None:
    real = target.resolve()
    before = snapshot(box, skip=real)
    written = write_results(results, target, force=force)
    assert written == real
    assert WRITTEN <= set(os.listdir(real))
    assert json.loads((real / "summary.json").read_text())["completed"] is True
    after = snapshot(box, skip=real)
    created = {
        str(p.relative_to(box))
        for p in real.parents
        if box in p.parents and str(p.relative_to(box)) not in before
    }
    assert {k: v for k, v in after.items() if k not in created} == before  # no temporary folder left
    assert all(stat.S_ISDIR(after[k][0]) for k in created)  # only the missing parents were created


# --- the ways of naming an output ---------------------------------------------------------


def test_a_missing_folder_is_created(results, sandbox):
    assert_written(results, sandbox, sandbox / "new" / "out")


def test_a_path_with_spaces(results, sandbox):
    assert_written(results, sandbox, sandbox / "my results" / "run 1")


def test_an_existing_empty_folder_is_filled(results, sandbox):
    (sandbox / "empty").mkdir()
    assert_written(results, sandbox, sandbox / "empty")


def test_a_non_empty_folder_is_refused_even_with_force(results, sandbox):
    assert_refused(results, sandbox.parent, sandbox, "slipbeam did not write", force=False)
    assert_refused(results, sandbox.parent, sandbox, "slipbeam did not write", force=True)
    assert_refused(results, sandbox, sandbox / "src", "main.c", force=True)


def test_a_regular_file_is_refused(results, sandbox):
    assert_refused(results, sandbox, sandbox / "thesis.tex", "is a file, not a folder")


def test_a_named_pipe_is_refused(results, sandbox):
    os.mkfifo(sandbox / "pipe")
    assert_refused(results, sandbox, sandbox / "pipe", "named pipe")


def test_a_device_is_refused(results, sandbox):
    if os.geteuid() == 0:  # a copy of /dev/null, as the probe made it
        os.mknod(sandbox / "null", stat.S_IFCHR | 0o666, os.makedev(1, 3))
        assert_refused(results, sandbox, sandbox / "null", "character device")
    # the real one is only checked: check() writes nothing
    with pytest.raises(outdir.OutputFolderError, match="/dev/null is a character device"):
        outdir.check("/dev/null", "run", force=True)
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_the_empty_path_is_refused(results, sandbox, monkeypatch):
    monkeypatch.chdir(sandbox)
    assert_refused(results, sandbox, "", "the output path is empty")
    assert_refused(results, sandbox, "  ", "the output path is empty")


def test_the_working_folder_and_its_ancestors_are_refused(results, sandbox, monkeypatch):
    (sandbox / "empty").mkdir()
    monkeypatch.chdir(sandbox / "empty")  # even an empty working folder is not replaced
    assert_refused(results, sandbox, ".", "is the working folder", force=True)
    assert_refused(results, sandbox, "..", "slipbeam did not write|contains it", force=True)


def test_symbolic_links(results, sandbox):
    (sandbox / "empty").mkdir()
    (sandbox / "to_empty").symlink_to(sandbox / "empty")
    (sandbox / "to_src").symlink_to(sandbox / "src")
    (sandbox / "dangling").symlink_to(sandbox / "nowhere")
    assert_refused(results, sandbox, sandbox / "to_src", "slipbeam did not write", force=True)
    assert_refused(results, sandbox, sandbox / "dangling", "symbolic link to a missing path")
    assert_written(results, sandbox, sandbox / "to_empty")
    assert (sandbox / "to_empty").is_symlink()  # the link stays; the folder it names is written


def test_a_read_only_folder(results, sandbox):
    """As a user: refused with a clean OSError, nothing changed. As root (CI), permission bits do
    not bind and the write succeeds; either way nothing outside the output changes."""
    (sandbox / "ro").mkdir()
    os.chmod(sandbox / "ro", 0o555)
    try:
        before = snapshot(sandbox, skip=sandbox / "ro" / "out")
        try:
            write_results(results, sandbox / "ro" / "out")
        except PermissionError:
            assert not (sandbox / "ro" / "out").exists()
        else:
            assert WRITTEN <= set(os.listdir(sandbox / "ro" / "out"))
        assert snapshot(sandbox, skip=sandbox / "ro" / "out") == before
    finally:
        os.chmod(sandbox / "ro", 0o755)


def test_a_parent_that_is_a_file_is_refused(results, sandbox):
    assert_refused(results, sandbox, sandbox / "thesis.tex" / "out", "is not a folder")


# --- previous outputs ----------------------------------------------------------------------


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2", "two-renames"])
def test_a_previous_output_is_replaced_only_with_force(results, sandbox, monkeypatch, exchange):
    if not exchange:
        monkeypatch.setenv("SLIPBEAM_NO_RENAME_EXCHANGE", "1")
    out = sandbox / "out"
    write_results(results, out)
    (out / "summary.txt").write_text("an old summary\n")  # slipbeam's own file, changed
    assert_refused(results, sandbox, out, "previous slipbeam run output: add --force")
    assert_written(results, sandbox, out, force=True)
    assert (out / "summary.txt").read_text() != "an old summary\n"


def test_a_previous_output_with_user_files_is_refused_even_with_force(results, sandbox):
    out = sandbox / "out"
    write_results(results, out)
    (out / "notes.txt").write_text("my notes\n")
    (out / "extra").mkdir()
    assert_refused(results, sandbox, out, "other files were added \\(extra, notes.txt\\)", force=True)


def test_a_folder_with_a_foreign_or_unfinished_marker_is_not_an_output(results, sandbox):
    out = sandbox / "out"
    out.mkdir()
    (out / outdir.MARKER).write_text('{"state": "complete"}')  # not slipbeam's format
    assert_refused(results, sandbox, out, "slipbeam did not write", force=True)
    (out / outdir.MARKER).write_text(json.dumps({"slipbeam_output": 1, "state": "writing"}))
    assert_refused(results, sandbox, out, "slipbeam did not write", force=True)


# --- interrupted and killed writers -----------------------------------------------------------


def dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_an_error_while_writing_leaves_nothing(results, sandbox, monkeypatch):
    out = sandbox / "out"
    write_results(results, out)
    before = snapshot(sandbox)

    def broken(*args, **kwargs):
        raise KeyboardInterrupt  # what the SIGTERM handler raises

    monkeypatch.setattr("slipbeam.output._write_results_json", broken)
    with pytest.raises(KeyboardInterrupt):
        write_results(results, out, force=True)
    assert snapshot(sandbox) == before  # the previous output intact, no temporary folder


def test_stale_temporary_folders_of_a_killed_writer_are_removed(results, sandbox):
    """A writer killed with SIGKILL in the middle of writing leaves its temporary folder; the
    next write to the same output removes it (and leaves one of a running writer alone)."""
    out = sandbox / "out"
    script = textwrap.dedent(
        f"""
        import sys, time
        from slipbeam import outdir
        with outdir.writing({str(out)!r}, "run") as tmp:
            (tmp / "nodes.csv").write_text("half a table")
            print(tmp, flush=True)
            time.sleep(600)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert p.stdout is not None
    tmp = Path(p.stdout.readline().strip())
    assert tmp.parent == sandbox and tmp.name.startswith(".out.tmp-")
    # while the writer runs, another write leaves its folder alone
    other = sandbox / "out-running"
    write_results(results, other)
    write_results(results, out)  # the target is still missing: written beside the live writer
    assert tmp.is_dir()
    p.kill()
    p.wait()
    write_results(results, out, force=True)
    assert not tmp.exists()
    assert [n for n in os.listdir(sandbox) if n.startswith(".out.")] == []


def test_a_switch_killed_between_its_two_renames_is_recovered(results, sandbox):
    """Killed after ``out`` was renamed aside and before the new folder took its place: the next
    write moves the old output back (without --force it then refuses to replace it)."""
    out = sandbox / "out"
    write_results(results, out)
    old_summary = (out / "summary.json").read_bytes()
    marker = json.loads((out / outdir.MARKER).read_text())
    marker["pid"] = dead_pid()
    (out / outdir.MARKER).write_text(json.dumps(marker))
    os.rename(out, sandbox / ".out.old-abc123")
    half = sandbox / ".out.tmp-def456"
    half.mkdir()
    (half / outdir.MARKER).write_text(
        json.dumps({"slipbeam_output": 1, "state": "complete", "pid": dead_pid()})
    )
    with pytest.raises(outdir.OutputFolderError, match="add --force"):
        write_results(results, out)
    assert (out / "summary.json").read_bytes() == old_summary
    assert [n for n in os.listdir(sandbox) if n.startswith(".out.")] == []


# --- the command line ---------------------------------------------------------------------


def cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "slipbeam", *args], capture_output=True, text=True, cwd=cwd, check=False
    )


@pytest.mark.parametrize(
    ("target", "message"),
    [
        (".", "is the working folder"),
        ("", "the output path is empty"),
        ("src", "slipbeam did not write"),
        ("thesis.tex", "is a file, not a folder"),
    ],
    ids=["dot", "empty", "non-empty", "file"],
)
@pytest.mark.parametrize("command", ["run", "sweep"])
def test_the_commands_refuse_before_running(sandbox, target, message, command):
    if command == "sweep":
        sweep = sandbox / "s.toml"
        sweep.write_text(
            'model = "model.json"\n[sampling]\nmethod = "grid"\n'
            '[[parameters]]\npath = "connection.shear.k"\nvalues = [50.0, 100.0]\n'
        )
        args = ["sweep", "s.toml", "--backend", "serial", "-q"]
    else:
        args = ["run", "model.json", "-q"]
    before = snapshot(sandbox)
    p = cli(*args, "-o", target, "--force", cwd=sandbox)
    assert p.returncode == 4, p.stderr
    assert message in p.stderr and "nothing was run or written" in p.stderr
    assert "Traceback" not in p.stderr
    assert snapshot(sandbox) == before


def test_run_twice_needs_force(sandbox):
    assert cli("run", "model.json", "-o", "out", "-q", cwd=sandbox).returncode == 0
    p = cli("run", "model.json", "-o", "out", "-q", cwd=sandbox)
    assert p.returncode == 4 and "add --force" in p.stderr
    assert cli("run", "model.json", "-o", "out", "-q", "--force", cwd=sandbox).returncode == 0


def test_validate_keeps_the_other_files_of_its_folder(sandbox):
    """``validate -o DIR`` writes DIR/validation.md and DIR/validation/ beside the user's files;
    a validation.md it did not write is refused before any study runs."""
    (sandbox / "validation.md").write_text("# my own notes\n")
    before = snapshot(sandbox)
    start = time.monotonic()
    p = cli("validate", "-o", ".", "--force", cwd=sandbox)
    assert p.returncode == 4 and "validation.md was not written by slipbeam validate" in p.stderr
    assert time.monotonic() - start < 30  # refused before the studies (which take about 40 s)
    assert snapshot(sandbox) == before


def test_sigterm_while_writing_leaves_the_previous_output(results, sandbox):
    """SIGTERM during the write (the handler raises KeyboardInterrupt inside the block): the
    temporary folder is removed, the previous complete output stays, exit 130."""
    out = sandbox / "out"
    write_results(results, out)
    before = snapshot(sandbox)
    script = textwrap.dedent(
        f"""
        import signal, sys, time
        from slipbeam import outdir

        def term(signum, frame):
            raise KeyboardInterrupt

        signal.signal(signal.SIGTERM, term)
        try:
            with outdir.writing({str(out)!r}, "run", force=True) as tmp:
                (tmp / "nodes.csv").write_text("half a table")
                print(tmp, flush=True)
                time.sleep(600)
        except KeyboardInterrupt:
            sys.exit(130)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert p.stdout is not None
    tmp = Path(p.stdout.readline().strip())
    assert tmp.is_dir()
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=60) == 130
    assert snapshot(sandbox) == before


def test_written_folders_and_files_take_the_umask_mode(results, tmp_path):
    """An output folder and a file written whole (checkpoint, script) get the modes a plain
    ``mkdir`` and ``open`` would give under the process's umask (0777 / 0666 masked), not the
    private 0700 / 0600 of the temporary names they are written under."""
    old = os.umask(0o027)
    try:
        out = write_results(results, tmp_path / "out")
        assert stat.S_IMODE(out.stat().st_mode) == 0o750
        assert all(stat.S_IMODE(f.stat().st_mode) == 0o640 for f in out.iterdir() if f.is_file())
        _write_atomic(tmp_path / "c.ckpt", b"whole")  # checkpoints, Model.to_opensees(path)
        assert stat.S_IMODE((tmp_path / "c.ckpt").stat().st_mode) == 0o640
    finally:
        os.umask(old)
