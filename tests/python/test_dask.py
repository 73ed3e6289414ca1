"""depict.dask and depict batch on a real Dask LocalCluster of worker processes: sharded
sequences give the bytes of one sequential run; a worker killed in the middle of a task is
replaced and the job's outputs are complete and identical; a killed client's job resumes without
redoing what it wrote; bad items are recorded as failed while the others finish; bad manifests
exit with 2 and write nothing."""

import json
import os
import pathlib
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import depict
from conftest import cli_path, in_ci, run_cli

try:
    import distributed  # noqa: F401
except ImportError:  # scripts/install-deps.sh installs python3-distributed: CI must have it
    if in_ci():
        raise
    pytest.skip("Dask distributed is not installed (python3-distributed)",
                allow_module_level=True)
import depict.dask as dd  # noqa: E402


@pytest.fixture(scope="module")
def client():
    with dd.connect(workers=2) as c:
        yield c


def temporaries(folder):
    return [p.name for p in pathlib.Path(folder).iterdir() if ".tmp-" in p.name]


def sequential(tmp_path, name, args):
    """The frames of one `depict render` run."""
    d = tmp_path / name
    d.mkdir()
    run_cli("render", *args, "-o", d / "f.png")
    return {p.name: p.read_bytes() for p in sorted(d.glob("f_*.png"))}


SHOTS = {
    # strokes aging in and out; a pattern through its level-of-detail fold (dolly to 0.4: the
    # pattern scales 2.5x); the motion map of objects spinning at different speeds.
    "painterly": ["builtin:torus", "--style", "painterly", "--camera-path", "orbit:120+dolly:0.6"],
    "halftone": ["builtin:torus", "--style", "halftone", "--camera-path", "orbit:40+dolly:0.4"],
    "xtoon-motion": ["builtin:pair", "--style", "xtoon-motion", "--object-motion",
                     "0:spin:180+1:spin:30,x"],
}


def camera_of(args):
    cam = {}
    if "--camera-path" in args:
        cam["path"] = args[args.index("--camera-path") + 1]
    if "--object-motion" in args:
        cam["object_motion"] = args[args.index("--object-motion") + 1]
    return cam


@pytest.mark.parametrize("name", sorted(SHOTS))
def test_three_shards_give_the_bytes_of_one_run(tmp_path, client, name):
    args = SHOTS[name]
    frames = 30 if name == "painterly" else 12  # painterly: past its 10 exact frames a shard
    want = sequential(tmp_path, "one", [*args, "--size", "160x120", "--frames", frames])
    out = tmp_path / "shards"
    out.mkdir()
    # Each shard replaying from frame 0 by itself, then through a chain of checkpoints.
    for checkpoints in (False, True):
        out = tmp_path / f"shards-{checkpoints}"
        out.mkdir()
        recs = dd.render_sequence(args[0], args[2], frames, out / "f.png", shards=3,
                                  checkpoints=checkpoints, size=(160, 120),
                                  camera=camera_of(args), client=client, progress=False)
        assert all(r["status"] == "ok" for r in recs), recs
        shards = [r for r in recs if r["kind"] == "render"]
        states = [r for r in recs if r["kind"] == "state"]
        assert [r["figures"]["frames"] for r in shards] == [
            [a, b] for a, b in dd.shards_of(frames, 3)]
        margin = depict.exact_replay_frames(args[2])  # replayed exactly by the shard itself
        assert margin == (10 if name == "painterly" else 0)
        if checkpoints and margin == 0:  # each shard from its checkpoint, 4 frames a link
            assert [r["figures"]["replayed_frames"] for r in shards] == [0, 0, 0]
            assert [r["figures"]["replayed_frames"] for r in states] == [4, 4]
            assert sorted(p.name for p in out.glob("f.state-*")) == [
                "f.state-000004", "f.state-000008"]
        elif checkpoints:  # painterly: a shard replays the 10 frames before it exactly itself;
            # the second starts at 10 (from frame 0), the third from a state saved at 20 − 10
            assert [r["figures"]["replayed_frames"] for r in shards] == [0, 10, 10]
            assert [r["figures"]["replayed_frames"] for r in states] == [10]
            assert sorted(p.name for p in out.glob("f.state-*")) == ["f.state-000010"]
        else:
            assert [r["figures"]["replayed_frames"] for r in shards] == [
                a for a, _ in dd.shards_of(frames, 3)]
            assert states == []
        got = {p.name: p.read_bytes() for p in sorted(out.glob("f_*.png"))}
        assert sorted(got) == sorted(want)
        for f in want:
            assert got[f] == want[f], f"{name}: {f} differs from the sequential run"
        index = [json.loads(x) for x in (out / "f.index.jsonl").read_text().splitlines()]
        assert len(index) == len(recs) and all(r["status"] == "ok" for r in index)
        # Done already: a re-run skips every task.
        again = dd.render_sequence(args[0], args[2], frames, out / "f.png", shards=3,
                                   checkpoints=checkpoints, size=(160, 120),
                                   camera=camera_of(args), client=client, progress=False)
        assert {r["status"] for r in again} == {"skipped"}


def test_a_worker_killed_mid_task_is_replaced_and_the_frames_are_complete(tmp_path):
    args = ["builtin:torus", "--style", "painterly", "--camera-path", "orbit:90"]
    frames, size = 16, (240, 180)
    want = sequential(tmp_path, "one", [*args, "--size", "240x180", "--frames", frames])
    out = tmp_path / "shards"
    out.mkdir()
    result = {}
    with dd.connect(workers=2) as c:
        pids = c.run(os.getpid)

        def job():
            result["recs"] = dd.render_sequence(
                args[0], "painterly", frames, out / "f.png", shards=4, size=size,
                camera=camera_of(args), client=c, progress=False)

        t = threading.Thread(target=job)
        t.start()
        victim = None
        deadline = time.time() + 120
        while victim is None and time.time() < deadline and t.is_alive():
            busy = [w for w, keys in c.processing().items() if keys]
            if busy:
                time.sleep(0.3)  # into the task: replaying or painting
                victim = busy[0]
            else:
                time.sleep(0.05)
        assert victim is not None, "no task ran"
        os.kill(pids[victim], signal.SIGKILL)
        t.join(300)
        assert not t.is_alive()
        c.wait_for_workers(2, timeout=120)
        after = c.run(os.getpid)  # the nanny started a new worker process
        assert pids[victim] not in after.values() and len(after) == 2
    recs = result["recs"]
    assert all(r["status"] == "ok" for r in recs), recs
    assert len([r for r in recs if r["kind"] == "render"]) == 4
    got = {p.name: p.read_bytes() for p in sorted(out.glob("f_*.png"))}
    assert sorted(got) == sorted(want)
    assert all(got[f] == want[f] for f in want)
    assert temporaries(out) == []


def pictures(folder, n):
    """n small deterministic pictures (blobs of a few colours), as PNG files."""
    rng = np.random.default_rng(5)
    paths = []
    for i in range(n):
        a = np.zeros((48, 64, 3), np.uint8)
        for _ in range(4):
            c = rng.integers(0, 255, 3)
            y, x = rng.integers(0, 40), rng.integers(0, 56)
            a[y:y + 16, x:x + 20] = c
        p = folder / f"pic{i:02d}.png"
        depict.Image.from_numpy(a).write(str(p))
        paths.append(p)
    return paths


def test_a_killed_client_resumes_and_redoes_nothing_written(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    pictures(src, 24)
    out = tmp_path / "out"
    out.mkdir()
    manifest = tmp_path / "job.json"
    manifest.write_text(json.dumps({"job": "palettes", "inputs": "in/*.png", "output": "out",
                                    "options": {"max_colors": 4}}))
    cmd = [cli_path(), "batch", str(manifest), "--workers", "2", "--no-progress"]
    p = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    index = out / "index.jsonl"
    deadline = time.time() + 120
    while time.time() < deadline:
        done = index.read_text().count('"ok"') if index.exists() else 0
        if done >= 3 or p.poll() is not None:
            break
        time.sleep(0.02)
    os.killpg(p.pid, signal.SIGKILL)  # the client, its scheduler and its workers
    p.wait()
    time.sleep(0.5)
    written = {f.name: f.stat().st_mtime_ns for f in out.glob("*.palette.json")}
    assert written, "nothing was written before the kill"
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout.strip().splitlines()[-1])
    assert summary["items"] == 24 and summary["failed"] == 0
    assert summary["skipped"] == len(written)
    for f, mtime in written.items():
        assert (out / f).stat().st_mtime_ns == mtime, f"{f} was written again"
    assert len(list(out.glob("*.palette.json"))) == 24
    assert temporaries(out) == []
    # The outputs are depict.palette's.
    pic = src / "pic07.png"
    assert (out / "pic07.palette.json").read_text() == depict.palette(
        str(pic), max_colors=4, progress=False).to_json()


def square(path):
    d = depict.Drawing(100, 100)
    for k in range(3):  # a square drawn three times, a little apart
        pts = np.array([[10, 10], [90, 10], [90, 90], [10, 90], [10, 10]], np.float32) + k
        d.append(depict.Stroke(pts))
    d.write(str(path))


def test_bad_items_are_recorded_as_failed_and_the_rest_finish(tmp_path, client):
    src = tmp_path / "in"
    src.mkdir()
    good = pictures(src, 3)
    corrupt = src / "corrupt.png"
    corrupt.write_bytes(b"\x89PNG\r\n\x1a\n" + b"not a picture" * 10)
    out = tmp_path / "pal"
    out.mkdir()
    recs = dd.palettes([*good, corrupt], out, client=client, progress=False, max_colors=4)
    assert [r["status"] for r in recs] == ["ok", "ok", "ok", "failed"]
    assert "corrupt.png" in recs[3]["error"]
    assert len(recs[0]["figures"]["colors"]) <= 4
    # Simplification: an empty drawing fails, the square is simplified as depict simplify does.
    (src / "square.svg").unlink(missing_ok=True)
    square(src / "square.svg")
    (src / "empty.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg" width="10" '
                                   'height="10"></svg>')
    sim = tmp_path / "sim"
    sim.mkdir()
    recs = dd.simplify_all([src / "empty.svg", src / "square.svg"], sim, 6.0, client=client,
                           progress=False)
    assert [r["status"] for r in recs] == ["failed", "ok"], recs
    assert "empty.svg" in recs[0]["error"]
    run_cli("simplify", src / "square.svg", "-o", tmp_path / "cli.svg", "--epsilon", 6)
    assert (sim / "square.svg").read_text() == (tmp_path / "cli.svg").read_text()
    # Lines: an unreadable mesh fails, the cube gives its lines.
    (src / "cube.obj").write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n"
                                  "v 1 1 1\nv 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\n"
                                  "f 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n")
    (src / "broken.obj").write_text("this is not a mesh\n")
    lin = tmp_path / "lines"
    lin.mkdir()
    recs = dd.lines_all([src / "cube.obj", src / "broken.obj"], lin, size=(120, 90),
                        client=client, progress=False)
    assert [r["status"] for r in recs] == ["ok", "failed"], recs
    assert "broken.obj" in recs[1]["error"]
    assert recs[0]["figures"]["strokes"] > 0
    run_cli("lines", src / "cube.obj", "-o", tmp_path / "cube.svg", "--size", "120x90")
    assert (lin / "cube.svg").read_text() == (tmp_path / "cube.svg").read_text()
    for d in (out, sim, lin):
        assert temporaries(d) == []
        index = [json.loads(x) for x in (d / "index.jsonl").read_text().splitlines()]
        assert {r["status"] for r in index} == {"ok", "failed"}


def test_bad_manifests_exit_2_and_write_nothing(tmp_path):
    (tmp_path / "out").mkdir()
    cases = {
        "malformed.json": ('{"job": "palettes",\n "inputs": [}', "malformed.json:2"),
        "nojob.json": ('{"inputs": "x"}', "job must be one of"),
        "unknown.json": ('{"job": "palettes", "inputs": "*.png", "output": "out", "color": 1}',
                         "unknown key 'color'"),
        "noinputs.json": ('{"job": "palettes", "inputs": "none/*.png", "output": "out"}',
                          "matches no file"),
        "nooutput.json": ('{"job": "simplify", "inputs": "nooutput.json", "output": "missing", '
                          '"epsilon": 3}', "the folder does not exist"),
        "noeps.json": ('{"job": "simplify", "inputs": "noeps.json", "output": "out"}',
                       "epsilon: required"),
        "frames.json": ('{"job": "render", "mesh": "builtin:cube", "frames": "ten", '
                        '"output": "out/f.png"}', "frames: expected int"),
    }
    for name, (text, message) in cases.items():
        (tmp_path / name).write_text(text)
    before = sorted(p.name for p in tmp_path.rglob("*"))
    for name, (_, message) in cases.items():
        r = run_cli("batch", tmp_path / name, expect=2)
        assert message in r.stderr, (name, r.stderr)
    r = run_cli("batch", tmp_path / "absent.json", expect=2)
    assert "absent.json: no such file" in r.stderr
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_a_render_manifest_through_depict_batch(tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "job.json").write_text(json.dumps({
        "job": "render", "mesh": "builtin:torus", "style": "hatching", "frames": 6,
        "output": "out/f.png", "shards": 2, "size": [120, 90], "camera": {"path": "orbit:60"}}))
    r = run_cli("batch", tmp_path / "job.json", "--workers", "2", "--no-progress")
    assert json.loads(r.stdout.strip().splitlines()[-1])["ok"] == 3  # 2 shards, 1 checkpoint
    want = sequential(tmp_path, "one", ["builtin:torus", "--style", "hatching", "--size",
                                        "120x90", "--frames", 6, "--camera-path", "orbit:60"])
    for f, data in want.items():
        assert (tmp_path / "out" / f).read_bytes() == data, f


def listening(pids):
    """The local addresses (hex ip, port) of the TCP sockets these processes listen on."""
    inodes = set()
    for pid in pids:
        fd_dir = pathlib.Path(f"/proc/{pid}/fd")
        for fd in fd_dir.iterdir():
            try:
                target = os.readlink(fd)
            except OSError:
                continue
            if target.startswith("socket:["):
                inodes.add(target[8:-1])
    found = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in pathlib.Path(table).read_text().splitlines()[1:]:
            f = line.split()
            if f[3] == "0A" and f[9] in inodes:  # LISTEN
                ip, port = f[1].split(":")
                found.append((ip, int(port, 16)))
    return found


def test_the_local_cluster_listens_on_localhost_only(client):
    addr = client.scheduler.address
    assert addr.startswith("tcp://127.0.0.1:"), addr
    pids = [os.getpid(), *client.run(os.getpid).values()]
    sockets = listening(pids)
    assert len(sockets) >= 4  # the scheduler, its dashboard, two workers (and their servers)
    loopback = ("0100007F", "0000000000000000FFFF00000100007F", "00000000000000000000000001000000")
    for ip, port in sockets:
        assert ip in loopback, f"port {port} listens beyond this machine ({ip})"


def test_a_running_scheduler_by_its_address(tmp_path, client):
    src = tmp_path / "in"
    src.mkdir()
    paths = pictures(src, 4)
    out = tmp_path / "out"
    out.mkdir()
    recs = dd.palettes(paths, out, scheduler=client.scheduler.address, progress=False,
                       max_colors=4)
    assert [r["status"] for r in recs] == ["ok"] * 4
    workers = set(client.scheduler_info()["workers"])
    assert {r["worker"].split(":")[1] for r in recs} <= {
        str(pid) for pid in client.run(os.getpid).values()}
    assert workers  # the tasks ran on the cluster's workers, not in this process


def test_shards_cover_the_frames_once():
    for frames in (1, 2, 7, 100):
        for shards in (1, 3, 8, 200):
            cut = dd.shards_of(frames, shards)
            covered = [i for a, b in cut for i in range(a, b + 1)]
            assert covered == list(range(frames))
            assert all(a <= b for a, b in cut)
    assert dd.frame_paths("x/f.png", 1) == ["x/f.png"]
    assert dd.frame_paths("x/f.png", 3)[2] == "x/f_0002.png"
