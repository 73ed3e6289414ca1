"""depict.dask: depict's batch work on a Dask cluster, from a laptop to Slurm or Kubernetes.

Four jobs map depict over a collection, one task per item (per shard for a sequence):

    render_sequence(mesh, style, frames, output, shards=...)   frames of one shot, in shards
    palettes(images, out_dir, ...)                             a palette (.json) per picture
    simplify_all(drawings, out_dir, epsilon, ...)              a simplified .svg per drawing
    lines_all(meshes, out_dir, ...)                            a line drawing (.svg) per mesh

Each writes every output atomically (a temporary file renamed into place, so an output that
exists is complete) and a JSON-lines index, one record per item as it finishes: the input, the
outputs, the figures depict reported, the seconds and the worker, or the error of an item that
failed. A bad item is recorded as failed and the others go on. A re-run of the same job skips the
items whose outputs are all there (resume: after a crash, a killed client or a cancelled job,
nothing already written is redone). A worker that dies in the middle of a task is replaced and
its task retried by Dask on another worker.

Sharded sequences are exact: a shard renders frames A..B as `depict render --frame-range A:B`
does, replaying the state before A (painterly aging, the pattern frames, the motion map's camera)
without drawing, so every frame has the bytes of one sequential run (docs/scale.md).

Where the work runs: ``client=`` a dask.distributed Client, or ``scheduler="tcp://host:8786"``
(or "tls://…" with ``security=``, a distributed.Security), or by default a LocalCluster of
``workers`` processes with one thread each, bound to 127.0.0.1 (nothing listens beyond this
machine). ``python3 -m depict.dask MANIFEST`` (``depict batch MANIFEST``) runs a job described
in a JSON file.
"""

from __future__ import annotations

import contextlib
import json
import os
import pathlib
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Iterator, Sequence

__all__ = [
    "connect", "render_sequence", "palettes", "simplify_all", "lines_all", "run_manifest",
    "frame_paths", "shards_of", "Item",
]

_TEMP_MARK = ".tmp-"  # depict's atomic writes: .NAME.tmp-XXXXXX beside NAME


# --------------------------------------------------------------------------------------------
# Where the work runs


@contextlib.contextmanager
def connect(scheduler: str | None = None, *, workers: int | None = None,
            security: Any = None) -> Iterator[Any]:
    """A dask.distributed Client for the block: to ``scheduler`` when given, else to a new
    LocalCluster of ``workers`` worker processes (default: the machine's cores), one thread
    each, its scheduler, workers and dashboards bound to 127.0.0.1; closed (and the cluster stopped) at
    the end of the block."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler, security=security)
        try:
            yield client
        finally:
            client.close()
        return
    n = workers or os.cpu_count() or 1
    if n < 1:
        raise ValueError("workers must be at least 1")
    cluster = LocalCluster(
        n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
        # Every HTTP server on the loopback too (the scheduler's dashboard, each worker's):
        # Dask binds them to all interfaces unless told.
        dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0",
        silence_logs=40, security=security)
    client = Client(cluster, security=security)
    try:
        yield client
    finally:
        client.close()
        cluster.close()


@contextlib.contextmanager
def _client_for(client, scheduler, workers, security) -> Iterator[Any]:
    if client is not None:
        yield client
    else:
        with connect(scheduler, workers=workers, security=security) as c:
            yield c


# --------------------------------------------------------------------------------------------
# Items and the engine


@dataclass
class Item:
    """One task: `kind` names the function run on the worker (see _TASKS), `params` its
    arguments (plain data: paths, numbers, dicts), `outputs` the files it writes."""

    key: str
    kind: str
    input: str
    outputs: list[str]
    params: dict[str, Any] = field(default_factory=dict)
    after: str | None = None  #: the key of an item whose outputs this one reads

    def complete(self) -> bool:
        return all(os.path.isfile(p) for p in self.outputs)


def _remove_temporaries(outputs: Iterable[str]) -> int:
    """Remove what an interrupted atomic write of these outputs left (a killed worker): the
    temporary files .NAME.tmp-* beside each output. Returns how many."""
    removed = 0
    by_dir: dict[str, set[str]] = {}
    for p in outputs:
        d, name = os.path.split(os.path.abspath(p))
        by_dir.setdefault(d, set()).add(name)
    for d, names in by_dir.items():
        try:
            entries = os.listdir(d)
        except OSError:
            continue
        for e in entries:
            if e.startswith(".") and _TEMP_MARK in e:
                target = e[1:e.index(_TEMP_MARK)]
                if target in names:
                    with contextlib.suppress(OSError):
                        os.remove(os.path.join(d, e))
                        removed += 1
    return removed


def _run_task(kind: str, params: dict[str, Any], outputs: list[str],
              after: dict[str, Any] | None = None) -> dict[str, Any]:
    """On a worker: run one item; never raises for a bad item (its record says why). `after`:
    the record of the item it waits for (Dask passes it once that one is done)."""
    import socket

    t0 = time.perf_counter()
    record: dict[str, Any] = {"worker": f"{socket.gethostname()}:{os.getpid()}"}
    _use_the_workers_threads()
    try:
        if after is not None and after.get("status") == "failed":
            raise RuntimeError(f"{after.get('item')} failed: {after.get('error')}")
        record["figures"] = _TASKS[kind](params, outputs)
        record["status"] = "ok"
    except Exception as e:  # noqa: BLE001 - a bad item is recorded, not raised
        record["status"] = "failed"
        # Outputs it wrote before failing are whole files (atomic writes); a re-run redoes the
        # item, since not all of them are there.
        record["error"] = f"{type(e).__name__}: {e}"
    record["seconds"] = round(time.perf_counter() - t0, 6)
    return record


_threads_set = False


def _use_the_workers_threads() -> None:
    """depict's parallel work on a worker uses that worker's threads (DEPICT_THREADS, else the
    worker's nthreads), not every core of the machine: W one-thread workers on W cores then run
    W items at a time without oversubscribing."""
    global _threads_set
    if _threads_set:
        return
    _threads_set = True
    n = os.environ.get("DEPICT_THREADS")
    if not n:
        try:
            from distributed import get_worker

            n = get_worker().state.nthreads
        except (ImportError, ValueError, AttributeError):
            return  # not on a worker (a synchronous scheduler): leave depict as it is
    import depict

    depict.set_threads(int(n))


def run(items: Sequence[Item], index: str | os.PathLike, *, client=None,
        scheduler: str | None = None, workers: int | None = None, security: Any = None,
        progress: bool | None = None, retries: int = 2,
        chunk: int | None = None) -> list[dict[str, Any]]:
    """Run `items` (skipping those whose outputs are complete), appending a record per item to
    the JSON-lines `index`; returns the records of this run, in the items' order. `chunk`:
    independent items per task (default: about eight tasks per thread of the cluster)."""
    keys = [it.key for it in items]
    if len(set(keys)) != len(keys):
        raise ValueError("two items of one job have the same key")
    seen: dict[str, str] = {}
    for it in items:
        for p in it.outputs:
            p = os.path.abspath(p)
            if p in seen:
                raise ValueError(f"{it.input} and {seen[p]} would both write {p}")
            seen[p] = it.input
    index = os.fspath(index)
    if os.path.dirname(os.path.abspath(index)):
        os.makedirs(os.path.dirname(os.path.abspath(index)), exist_ok=True)
    all_outputs = [p for it in items for p in it.outputs]
    _remove_temporaries(all_outputs)
    records: dict[str, dict[str, Any]] = {}
    pending = []
    for it in items:
        if it.complete():
            records[it.key] = {"status": "skipped", "reason": "outputs complete"}
        else:
            pending.append(it)
    with open(index, "a", encoding="utf-8") as log:

        def note(it: Item, rec: dict[str, Any]) -> None:
            full = {"item": it.key, "kind": it.kind, "input": it.input, "outputs": it.outputs,
                    **rec}
            records[it.key] = full
            log.write(json.dumps(full, sort_keys=True) + "\n")
            log.flush()

        for it in items:
            if it.key in records:
                note(it, records[it.key])
        if pending:
            with _client_for(client, scheduler, workers, security) as c:
                _say_where(c, len(pending), len(items))
                futures: dict[Any, list[Item]] = {}
                by_key = {}
                waited = {it.after for it in pending if it.after}
                chained = [it for it in pending if it.after or it.key in waited]
                free = [it for it in pending if not (it.after or it.key in waited)]
                for it in chained:  # one task each, after the one it waits for
                    dep = by_key.get(it.after)
                    f = c.submit(_run_task, it.kind, it.params, it.outputs, dep,
                                 key=f"depict-{it.key}", pure=False, retries=retries)
                    futures[f] = [it]
                    by_key[it.key] = f
                # Independent items in chunks, a few per thread of the cluster: the scheduler's
                # cost is per task (milliseconds), and small items (a thumbnail's palette)
                # would spend as long being scheduled as being run.
                size = chunk or _chunk_size(len(free), sum(c.nthreads().values()))
                for k in range(0, len(free), size):
                    part = free[k:k + size]
                    f = c.submit(_run_chunk, [(it.kind, it.params, it.outputs) for it in part],
                                 key=f"depict-chunk-{part[0].key}-{len(part)}", pure=False,
                                 retries=retries)
                    futures[f] = part
                from distributed import as_completed

                bar = _bar(len(pending), progress)
                try:
                    for f in as_completed(list(futures)):
                        its = futures[f]
                        if f.status == "finished":
                            recs = f.result()
                            recs = recs if isinstance(recs, list) else [recs]
                        else:  # the task itself died (its workers killed more than `retries`)
                            recs = [{"status": "failed", "error": _future_error(f)}] * len(its)
                        for it, rec in zip(its, recs):
                            note(it, rec)
                        if bar:
                            bar.update(len(its))
                finally:
                    if bar:
                        bar.close()
                    _remove_temporaries(all_outputs)
    return [records[k] for k in keys]


def _chunk_size(items: int, threads: int) -> int:
    """Items per task: about eight tasks per thread, at most 32 items a task."""
    return max(1, min(32, items // max(1, 8 * threads)))


def _run_chunk(parts: list[tuple[str, dict[str, Any], list[str]]]) -> list[dict[str, Any]]:
    return [_run_task(kind, params, outputs) for kind, params, outputs in parts]


def _future_error(f) -> str:
    try:
        e = f.exception()
    except Exception as ex:  # noqa: BLE001
        e = ex
    return f"{type(e).__name__}: {e}"


def _say_where(client, pending: int, total: int) -> None:
    link = getattr(client, "dashboard_link", None)
    try:
        nworkers = len(client.scheduler_info().get("workers", {}))
    except Exception:  # noqa: BLE001 - only for the message
        nworkers = "?"
    msg = f"depict.dask: {pending} of {total} items to run on {nworkers} workers"
    if link:
        msg += f"; dashboard {link}"
    print(msg, file=sys.stderr, flush=True)


def _bar(total: int, progress: bool | None):
    if progress is False:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover
        return None
    return tqdm(total=total, desc="depict.dask", disable=None if progress is None else False)


# --------------------------------------------------------------------------------------------
# The tasks (run on the workers; each imports depict there)


def _render_call(p: dict[str, Any], **extra):
    import depict

    return depict.render(
        p["mesh"], p["style"], size=tuple(p["size"]), camera=p.get("camera"),
        frames=p["frames"], seed=p["seed"], samples=p["samples"],
        crease_angle=p["crease_angle"], light_orbit=p["light_orbit"],
        frame_range=tuple(p["range"]), load_state=p.get("load_state"), progress=False, **extra)


def _task_render(p: dict[str, Any], outputs: list[str]) -> dict[str, Any]:
    images, report = _render_call(p)
    for img, path in zip(images, outputs):
        img.write(path)
    return {"frames": p["range"], "replayed_frames": report["replayed_frames"],
            "replay_seconds": report["replay_seconds"], "render_seconds": report["seconds"],
            "gl_renderer": report["gl_renderer"]}


def _task_state(p: dict[str, Any], outputs: list[str]) -> dict[str, Any]:
    """The state at frame range[0], replayed from the previous checkpoint (or frame 0) for
    visibility only: the shard that loads it replays the exact tail itself, so the chain (the
    sequence's critical path) never pays for it."""
    _, report = _render_call(p, save_state=outputs[0], state_only="replay")
    return {"frame": p["range"][0], "replayed_frames": report["replayed_frames"],
            "replay_seconds": report["replay_seconds"]}


def _task_palette(p: dict[str, Any], outputs: list[str]) -> dict[str, Any]:
    import depict

    pal = depict.palette(p["image"], progress=False, **p["options"])
    if len(outputs) > 1:
        pal.swatch().write(outputs[1])  # atomic, as every depict writer
    pal.write(outputs[0])
    return {"colors": [q.hex for q in pal.prototypes],
            "shares": [round(q.share, 6) for q in pal.prototypes]}


def _task_simplify(p: dict[str, Any], outputs: list[str]) -> dict[str, Any]:
    import depict

    d = depict.Drawing.read(p["drawing"])
    if len(d) == 0:
        raise depict.InputError(f"{p['drawing']}: the drawing has no strokes")
    s = depict.simplify(d, p["epsilon"], progress=False, **p["options"])
    s.drawing.write(outputs[0])
    rep = s.report
    return {k: rep[k] for k in ("input_strokes", "output_strokes", "clusters", "epsilon")
            if k in rep}


def _task_lines(p: dict[str, Any], outputs: list[str]) -> dict[str, Any]:
    import depict

    drawings, report = depict.lines(p["mesh"], size=tuple(p["size"]), camera=p.get("camera"),
                                    progress=False, **p["options"])
    drawings[0].write(outputs[0])
    return {"strokes": len(drawings[0]), **{k: v for k, v in report["frames"][0].items()
                                            if isinstance(v, (int, float))}}


_TASKS: dict[str, Callable[[dict[str, Any], list[str]], dict[str, Any]]] = {
    "render": _task_render, "state": _task_state, "palette": _task_palette, "simplify": _task_simplify,
    "lines": _task_lines,
}


# --------------------------------------------------------------------------------------------
# The jobs


def frame_paths(output: str | os.PathLike, frames: int) -> list[str]:
    """The files `depict render -o OUTPUT --frames N` writes: OUTPUT itself for one frame,
    STEM_0000.png … for several."""
    out = pathlib.Path(output)
    if frames == 1:
        return [str(out)]
    return [str(out.with_name(f"{out.stem}_{i:04d}{out.suffix}")) for i in range(frames)]


def shards_of(frames: int, shards: int) -> list[tuple[int, int]]:
    """Frames 0..frames−1 cut into `shards` contiguous ranges (first, last), as even as they go."""
    shards = max(1, min(shards, frames))
    cuts = [round(k * frames / shards) for k in range(shards + 1)]
    return [(cuts[k], cuts[k + 1] - 1) for k in range(shards)]


def _check_dir(out_dir) -> str:
    out_dir = os.fspath(out_dir)
    if not os.path.isdir(out_dir):
        raise ValueError(f"{out_dir}: the output folder does not exist")
    return out_dir


def _key(kind: str, path: str) -> str:
    return f"{kind}-{os.path.abspath(path)}"


def render_sequence(mesh: str | os.PathLike, style: Any, frames: int, output: str | os.PathLike,
                    *, shards: int | None = None, checkpoints: bool = True,
                    size: tuple[int, int] = (800, 600),
                    camera: dict[str, Any] | None = None, seed: int = 1, samples: int = 0,
                    crease_angle: float = 0.0, light_orbit: float = 0.0,
                    index: str | os.PathLike | None = None, **where) -> list[dict[str, Any]]:
    """Render the `frames` frames of a shot (as depict.render / depict render with the same
    arguments) in `shards` contiguous shards (default: 2 per worker), one task each; writes
    OUTPUT_0000.png … and the index (default OUTPUT's stem + ".index.jsonl").

    With `checkpoints` (the default) a chain of small tasks replays the state from one shard's
    first frame to the next and saves it (OUTPUT's stem + ".state-NNNNNN", kept for re-runs),
    each shard starting from its checkpoint as soon as it exists: the state is replayed once
    over the sequence instead of once per shard from frame 0 (docs/scale.md). Without, every
    shard replays from frame 0 by itself."""
    if not isinstance(frames, int) or frames < 1:
        raise ValueError("frames must be a positive integer")
    out = pathlib.Path(output)
    if out.suffix.lower() != ".png":
        raise ValueError(f"{out}: the output must be a .png (frames are numbered after it)")
    _check_dir(out.parent if str(out.parent) else ".")
    mesh = os.fspath(mesh)
    if isinstance(style, os.PathLike):
        style = os.fspath(style)
    paths = frame_paths(out, frames)
    index = index or out.with_name(out.stem + ".index.jsonl")

    common = {"mesh": mesh, "style": style, "frames": frames, "size": list(size),
              "camera": camera, "seed": seed, "samples": samples, "crease_angle": crease_angle,
              "light_orbit": light_orbit}
    base = os.path.abspath(out)
    import depict

    margin = depict.exact_replay_frames(style)  # the shard replays these frames exactly itself

    def items(n_shards):
        its, state, state_key, at = [], None, None, 0
        for first, last in shards_of(frames, n_shards):
            if checkpoints and first - margin > at:
                # The state `margin` frames before the shard, from the previous checkpoint.
                at = first - margin
                path = str(out.with_name(f"{out.stem}.state-{at:06d}"))
                key = f"state-{base}-{at}"
                its.append(Item(key, "state", mesh, [path],
                                {**common, "range": [at, frames - 1], "load_state": state},
                                after=state_key))
                state, state_key = path, key
            its.append(Item(f"render-{base}-{first}-{last}", "render", mesh,
                            paths[first:last + 1],
                            {**common, "range": [first, last], "load_state": state},
                            after=state_key))
        return its

    with _client_for(where.pop("client", None), where.pop("scheduler", None),
                     where.pop("workers", None), where.pop("security", None)) as c:
        n = shards or 2 * max(1, sum(c.nthreads().values()))
        return run(items(n), index, client=c, **where)


def palettes(images: Iterable[str | os.PathLike], out_dir: str | os.PathLike, *,
             swatches: bool = False, index: str | os.PathLike | None = None, **options
             ) -> list[dict[str, Any]]:
    """A palette per picture (depict.palette's options: max_colors, tolerance, …), written as
    OUT_DIR/STEM.palette.json (and STEM.swatch.png with `swatches`); index OUT_DIR/index.jsonl.
    Keyword arguments client, scheduler, workers, security, progress, retries say where it
    runs."""
    out_dir = _check_dir(out_dir)
    where = {k: options.pop(k) for k in list(options) if k in _WHERE}
    its = []
    for img in map(os.fspath, images):
        stem = pathlib.Path(img).stem
        outs = [os.path.join(out_dir, stem + ".palette.json")]
        if swatches:
            outs.append(os.path.join(out_dir, stem + ".swatch.png"))
        its.append(Item(_key("palette", img), "palette", img, outs,
                        {"image": img, "options": options}))
    return run(its, index or os.path.join(out_dir, "index.jsonl"), **where)


def simplify_all(drawings: Iterable[str | os.PathLike], out_dir: str | os.PathLike,
                 epsilon: float, *, index: str | os.PathLike | None = None, **options
                 ) -> list[dict[str, Any]]:
    """Each drawing (.svg, .scap, .jhf) simplified at `epsilon` (depict.simplify's options),
    written as OUT_DIR/STEM.svg; index OUT_DIR/index.jsonl."""
    out_dir = _check_dir(out_dir)
    where = {k: options.pop(k) for k in list(options) if k in _WHERE}
    its = [Item(_key("simplify", d), "simplify", d,
                [os.path.join(out_dir, pathlib.Path(d).stem + ".svg")],
                {"drawing": d, "epsilon": epsilon, "options": options})
           for d in map(os.fspath, drawings)]
    return run(its, index or os.path.join(out_dir, "index.jsonl"), **where)


def lines_all(meshes: Iterable[str | os.PathLike], out_dir: str | os.PathLike, *,
              size: tuple[int, int] = (800, 600), camera: dict[str, Any] | None = None,
              index: str | os.PathLike | None = None, **options) -> list[dict[str, Any]]:
    """Each mesh's lines (depict.lines' options: kinds, hidden, crease_angle, …) as
    OUT_DIR/STEM.svg; index OUT_DIR/index.jsonl."""
    out_dir = _check_dir(out_dir)
    where = {k: options.pop(k) for k in list(options) if k in _WHERE}
    its = [Item(_key("lines", m), "lines", m,
                [os.path.join(out_dir, pathlib.Path(m).stem + ".svg")],
                {"mesh": m, "size": list(size), "camera": camera, "options": options})
           for m in map(os.fspath, meshes)]
    return run(its, index or os.path.join(out_dir, "index.jsonl"), **where)


_WHERE = ("client", "scheduler", "workers", "security", "progress", "retries", "chunk")


# --------------------------------------------------------------------------------------------
# A job from a manifest: python3 -m depict.dask MANIFEST (depict batch MANIFEST)

_MANIFEST_KEYS = {
    "render": {"job", "mesh", "style", "frames", "output", "shards", "size", "camera", "seed",
               "samples", "crease_angle", "light_orbit", "index"},
    "palettes": {"job", "inputs", "output", "swatches", "index", "options"},
    "simplify": {"job", "inputs", "output", "epsilon", "index", "options"},
    "lines": {"job", "inputs", "output", "size", "camera", "index", "options"},
}


class ManifestError(ValueError):
    """A manifest that cannot run: its message names the file and the key."""


def _inputs(spec, base: pathlib.Path, where: str) -> list[str]:
    import glob

    if isinstance(spec, str):
        spec = [spec]
    if not isinstance(spec, list) or not all(isinstance(s, str) for s in spec) or not spec:
        raise ManifestError(f"{where}: inputs must be a path, a glob or a list of them")
    out = []
    for s in spec:
        p = s if os.path.isabs(s) else str(base / s)
        found = sorted(glob.glob(p)) if any(ch in s for ch in "*?[") else [p]
        if not found:
            raise ManifestError(f"{where}: inputs: '{s}' matches no file")
        for f in found:
            if not os.path.isfile(f):
                raise ManifestError(f"{where}: inputs: {f}: no such file")
        out += found
    return out


def run_manifest(path: str | os.PathLike, **where) -> list[dict[str, Any]]:
    """Run the job a JSON manifest describes (docs/scale.md): {"job": "render" | "palettes" |
    "simplify" | "lines", …}; relative paths are relative to the manifest's folder.
    \\raise ManifestError for a bad manifest, before anything runs or is written."""
    path = pathlib.Path(path)
    try:
        m = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ManifestError(f"{path}: no such file") from None
    except json.JSONDecodeError as e:
        raise ManifestError(f"{path}:{e.lineno}: malformed JSON: {e.msg}") from None
    if not isinstance(m, dict) or m.get("job") not in _MANIFEST_KEYS:
        raise ManifestError(f"{path}: job must be one of {', '.join(_MANIFEST_KEYS)}")
    job = m["job"]
    unknown = set(m) - _MANIFEST_KEYS[job]
    if unknown:
        raise ManifestError(f"{path}: unknown key {sorted(unknown)[0]!r} for a {job} job "
                            f"(valid: {', '.join(sorted(_MANIFEST_KEYS[job]))})")
    base = path.parent
    rel = (lambda p: p if os.path.isabs(p) else str(base / p))

    def need(key, kind):
        if key not in m:
            raise ManifestError(f"{path}: {key}: required for a {job} job")
        if not isinstance(m[key], kind):
            raise ManifestError(f"{path}: {key}: expected {kind.__name__}")
        return m[key]

    index = rel(m["index"]) if "index" in m else None
    try:
        if job == "render":
            mesh = need("mesh", str)
            mesh = mesh if mesh.startswith("builtin:") else rel(mesh)
            style = m.get("style", "toon")
            if isinstance(style, str) and (style.endswith(".json") or os.sep in style):
                style = rel(style)
            out = rel(need("output", str))
            if not os.path.isdir(os.path.dirname(out) or "."):
                raise ManifestError(f"{path}: output: the folder of {out} does not exist")
            return render_sequence(mesh, style, need("frames", int), out,
                                   shards=m.get("shards"), size=tuple(m.get("size", (800, 600))),
                                   camera=m.get("camera"), seed=m.get("seed", 1),
                                   samples=m.get("samples", 0),
                                   crease_angle=m.get("crease_angle", 0.0),
                                   light_orbit=m.get("light_orbit", 0.0), index=index, **where)
        inputs = _inputs(m.get("inputs"), base, f"{path}: inputs")
        out_dir = rel(need("output", str))
        if not os.path.isdir(out_dir):
            raise ManifestError(f"{path}: output: {out_dir}: the folder does not exist")
        options = m.get("options", {})
        if not isinstance(options, dict):
            raise ManifestError(f"{path}: options: expected an object")
        if job == "palettes":
            return palettes(inputs, out_dir, swatches=bool(m.get("swatches", False)),
                            index=index, **options, **where)
        if job == "simplify":
            eps = need("epsilon", (int, float))
            return simplify_all(inputs, out_dir, float(eps), index=index, **options, **where)
        return lines_all(inputs, out_dir, size=tuple(m.get("size", (800, 600))),
                         camera=m.get("camera"), index=index, **options, **where)
    except ValueError as e:
        if isinstance(e, ManifestError):
            raise
        raise ManifestError(f"{path}: {e}") from None


def main(argv: Sequence[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(
        prog="depict batch", description="Run a depict job (a JSON manifest) on a Dask cluster: "
        "a LocalCluster of worker processes on this machine by default.")
    ap.add_argument("manifest")
    ap.add_argument("--scheduler", help="a running scheduler, tcp://HOST:8786 (or tls://…)")
    ap.add_argument("--workers", type=int, help="LocalCluster worker processes (default: cores)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("depict: error: depict batch needs Dask distributed (Debian: python3-distributed; "
              "scripts/install-deps.sh installs it)", file=sys.stderr)
        return 1
    if a.workers is not None and a.workers < 1:
        print("depict: error: --workers must be at least 1", file=sys.stderr)
        return 2
    try:
        recs = run_manifest(a.manifest, scheduler=a.scheduler, workers=a.workers,
                            progress=False if a.no_progress else None)
    except ManifestError as e:
        print(f"depict: error: {e}", file=sys.stderr)
        return 2
    failed = sum(r["status"] == "failed" for r in recs)
    done = sum(r["status"] == "ok" for r in recs)
    skipped = sum(r["status"] == "skipped" for r in recs)
    print(json.dumps({"items": len(recs), "ok": done, "skipped": skipped, "failed": failed}))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
