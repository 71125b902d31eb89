"""Readers over generated and damaged files: MovingAI .map and .scen text, CARMEN laser lines, ROS
map_server maps (YAML + PGM) and saved map.npz files. A valid file reads back what was written (a
saved map bit for bit); a truncated, mutated or foreign one raises ValueError (or OSError for a file
that cannot be opened) whose message names the file."""

from __future__ import annotations

import gzip
import io
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

import gridnav
from counting import INPUT_ERRORS, tried
from strategies import geometries

DATA = Path(__file__).resolve().parents[2] / "data"
READ_ERRORS = (*INPUT_ERRORS, OSError)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp("generated")


def write(path: Path, content: bytes) -> Path:
    path.write_bytes(content)
    return path


@st.composite
def mutated(draw, content: bytes):
    """content truncated, with bytes flipped, inserted or deleted, or as is."""
    kind = draw(st.sampled_from(["truncate", "flip", "insert", "delete", "same"]))
    data = bytearray(content)
    if kind == "truncate":
        return bytes(data[:draw(st.integers(0, len(data)))])
    if kind == "same" or not data:
        return bytes(data)
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, max(len(data) - 1, 0)))
        if kind == "flip" and data:
            data[i] = draw(st.integers(0, 255))
        elif kind == "insert":
            data[i:i] = draw(st.binary(min_size=1, max_size=6))
        elif data:
            del data[i:i + draw(st.integers(1, 8))]
    return bytes(data)


# ---- MovingAI ----------------------------------------------------------------------------------

@st.composite
def movingai_maps(draw):
    w, h = draw(st.integers(1, 12)), draw(st.integers(1, 12))
    rows = ["".join(draw(st.lists(st.sampled_from(".GS@OTW"), min_size=w, max_size=w))) for _ in range(h)]
    newline = draw(st.sampled_from(["\n", "\r\n"]))
    return w, h, rows, newline.join(["type octile", f"height {h}", f"width {w}", "map", *rows]) + newline


@settings(max_examples=250)
@given(m=movingai_maps(), data=st.data())
def test_movingai_maps_read_back_or_are_refused_naming_the_file(m, data, workdir):
    tried()
    w, h, rows, text = m
    path = workdir / "generated.map"
    damaged = data.draw(st.booleans())
    content = data.draw(mutated(text.encode())) if damaged else text.encode()
    write(path, content)
    try:
        grid = gridnav.read_movingai_map(path)
    except READ_ERRORS as exc:
        assert damaged and str(path) in str(exc), str(exc)
        return
    g = grid.geometry
    if not damaged:
        assert (g.width, g.height) == (w, h)
        expected = np.array([[c not in ".GS" for c in row] for row in rows], dtype=np.uint8)
        np.testing.assert_array_equal(grid.cells, expected)
    assert set(np.unique(grid.cells)) <= {0, 1}


@st.composite
def scenario_lines(draw):
    lines = ["version 1"] if draw(st.booleans()) else []
    for _ in range(draw(st.integers(0, 5))):
        w, h = draw(st.integers(1, 300)), draw(st.integers(1, 300))
        fields = [draw(st.integers(0, 99)), "maps/x.map", w, h, draw(st.integers(0, w - 1)), draw(st.integers(0, h - 1)),
                  draw(st.integers(0, w - 1)), draw(st.integers(0, h - 1)), draw(st.floats(0, 1e4))]
        lines.append("\t".join(str(f) for f in fields))
    return lines


@settings(max_examples=250)
@given(lines=scenario_lines(), data=st.data())
def test_movingai_scenarios_read_back_or_are_refused_naming_the_file(lines, data, workdir):
    tried()
    text = "\n".join(lines) + "\n"
    path = workdir / "generated.scen"
    damaged = data.draw(st.booleans())
    write(path, data.draw(mutated(text.encode())) if damaged else text.encode())
    try:
        queries = gridnav.read_movingai_scenario(path)
    except READ_ERRORS as exc:
        assert damaged and str(path) in str(exc), str(exc)
        return
    for q in queries:
        assert 0 <= q.start[0] < q.map_width and 0 <= q.start[1] < q.map_height
        assert 0 <= q.goal[0] < q.map_width and 0 <= q.goal[1] < q.map_height
        assert math.isfinite(q.octile_length) and q.octile_length >= 0
    if not damaged:
        assert len(queries) == len([ln for ln in lines if not ln.startswith("version")])


# ---- CARMEN ------------------------------------------------------------------------------------

finite = st.floats(-1e4, 1e4, allow_nan=False)


@st.composite
def carmen_lines(draw):
    kind = draw(st.sampled_from(["FLASER", "ROBOTLASER1", "ODOM", "#"]))
    if kind == "FLASER":
        n = draw(st.sampled_from([180, 181, 360, 361]))
        ranges = draw(st.lists(st.floats(0, 80), min_size=n, max_size=n))
        pose = draw(st.tuples(finite, finite, st.floats(-7, 7)))
        words = ["FLASER", n, *ranges, *pose, *pose, draw(st.floats(0, 2e9)), "host", 1.5]
        return kind, pose, ranges, " ".join(str(w) for w in words)
    if kind == "ROBOTLASER1":
        n = draw(st.integers(1, 40))
        ranges = draw(st.lists(st.floats(0, 80), min_size=n, max_size=n))
        pose = draw(st.tuples(finite, finite, st.floats(-7, 7)))
        head = [0, -1.5, 3.1, 3.1 / max(n - 1, 1), 50.0, 0.01, 0]
        words = ["ROBOTLASER1", *head, n, *ranges, 0, *pose, *pose, 0, 0, 0, 0, 0, draw(st.floats(0, 2e9)), "host", 1.5]
        return kind, pose, ranges, " ".join(str(w) for w in words)
    return kind, None, None, "ODOM 1 2 3 0 0 0 1.0 host 1.0" if kind == "ODOM" else "# a comment"


@settings(max_examples=250)
@given(lines=st.lists(carmen_lines(), min_size=0, max_size=6), gz=st.booleans(), data=st.data())
def test_carmen_logs_read_back_or_are_refused_naming_the_file_and_line(lines, gz, data, workdir):
    tried()
    text = ("\n".join(line for _, _, _, line in lines) + "\n").encode()
    damaged = data.draw(st.booleans())
    content = data.draw(mutated(text)) if damaged else text
    if gz:
        content = gzip.compress(content, mtime=0)
        if damaged and data.draw(st.booleans()):
            content = data.draw(mutated(content))
    path = workdir / ("generated.log.gz" if gz else "generated.log")
    write(path, content)
    skip = data.draw(st.booleans())
    report = gridnav.formats.carmen.CarmenReport()
    try:
        scans = list(gridnav.read_carmen_log(path, skip_bad_lines=skip, report=report))
    except READ_ERRORS as exc:
        assert damaged and str(path) in str(exc), str(exc)
        return
    for s in scans:
        assert np.all(np.isfinite(s.ranges)) and np.all(s.ranges >= 0)
        assert all(map(math.isfinite, s.pose))
    if not damaged:
        expected = [(p, r) for kind, p, r, _ in lines if kind in ("FLASER", "ROBOTLASER1")]
        assert len(scans) == len(expected) and report.bad_lines == 0
        for s, (pose, ranges) in zip(scans, expected):
            np.testing.assert_array_equal(s.ranges, np.array(ranges))
            assert s.pose == pose


# ---- ROS map_server maps -----------------------------------------------------------------------

@settings(max_examples=150)
@given(pixels=st.integers(1, 10).flatmap(lambda h: st.integers(1, 10).flatmap(
           lambda w: st.lists(st.lists(st.integers(0, 255), min_size=w, max_size=w), min_size=h, max_size=h))),
       mode=st.sampled_from(["trinary", "scale", "raw"]), negate=st.integers(0, 1),
       thresholds=st.tuples(st.floats(0, 1), st.floats(0, 1)), resolution=st.floats(0.01, 5),
       damage=st.sampled_from([None, "image", "yaml"]), data=st.data())
def test_ros_maps_read_as_probabilities_or_are_refused_naming_the_file(pixels, mode, negate, thresholds, resolution,
                                                                       damage, data, workdir):
    tried()
    from PIL import Image

    image = np.array(pixels, dtype=np.uint8)
    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="PPM")
    document = {"image": "generated.pgm", "resolution": resolution, "origin": [1.0, -2.0, 0.0], "negate": negate,
                "occupied_thresh": max(thresholds), "free_thresh": min(thresholds), "mode": mode}
    text = yaml.safe_dump(document).encode()
    png = buffer.getvalue()
    if damage == "image":
        png = data.draw(mutated(png))
    elif damage == "yaml":
        text = data.draw(mutated(text))
    write(workdir / "generated.pgm", png)
    path = write(workdir / "generated.yaml", text)
    try:
        loaded = gridnav.read_ros_map(path)
    except READ_ERRORS as exc:
        assert damage is not None or thresholds[0] == thresholds[1], str(exc)
        assert str(path) in str(exc), str(exc)
        return
    p = loaded.grid.probabilities()
    assert np.all((p >= 0) & (p <= 1))
    lo = loaded.grid.log_odds
    assert np.all((lo >= loaded.grid.clamp_min) & (lo <= loaded.grid.clamp_max))
    if damage is None:
        assert loaded.grid.geometry.shape == image.shape
        assert loaded.grid.geometry.resolution == resolution


# ---- saved maps --------------------------------------------------------------------------------

@settings(max_examples=150)
@given(g=geometries(16), data=st.data(), frame=st.sampled_from(["image", "metric"]), with_model=st.booleans())
def test_saved_maps_reload_bit_for_bit(g, data, frame, with_model, workdir):
    tried()
    prior = data.draw(st.floats(-2, 2, width=32))
    grid = gridnav.LogOddsGrid(g, prior, -20.0 + prior, 20.0 + prior)
    values = data.draw(st.lists(st.floats(-30, 30, width=32), min_size=g.width * g.height,
                                max_size=g.width * g.height))
    grid.log_odds[...] = np.array(values, dtype=np.float32).reshape(g.shape)
    model = gridnav.SensorModel(data.draw(st.floats(0.01, 5)), -data.draw(st.floats(0.01, 5))) if with_model else None
    path = gridnav.save_map(workdir / "saved.npz", grid, model, frame)
    loaded = gridnav.load_map(path)
    assert loaded.grid.geometry == g and loaded.frame == frame
    assert loaded.grid.log_odds.tobytes() == grid.log_odds.tobytes()
    assert (loaded.grid.prior_log_odds, loaded.grid.clamp_min, loaded.grid.clamp_max) == \
        (grid.prior_log_odds, grid.clamp_min, grid.clamp_max)
    if with_model:
        assert (loaded.model.l_occ, loaded.model.l_free) == (model.l_occ, model.l_free)
    else:
        assert loaded.model is None


def _saved_map_bytes() -> bytes:
    grid = gridnav.LogOddsGrid(gridnav.GridGeometry(7, 5, 0.5, (1.0, 2.0)))
    grid.log_odds[...] = np.arange(35, dtype=np.float32).reshape(5, 7) / 7.0
    buffer = io.BytesIO()
    arrays = {"format_version": np.int64(1), "log_odds": grid.log_odds.copy(), "resolution": np.float64(0.5),
              "origin": np.array([1.0, 2.0]), "prior_log_odds": np.float64(0), "clamp_min": np.float64(-20),
              "clamp_max": np.float64(20), "frame": np.str_("image")}
    np.savez_compressed(buffer, **arrays)
    return buffer.getvalue()


SAVED_MAP = _saved_map_bytes()


def _foreign_zip(names) -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as z:
        for name in names:
            z.writestr(name, b"not an array")
    return buffer.getvalue()


@settings(max_examples=250)
@given(content=st.one_of(mutated(SAVED_MAP), st.binary(max_size=300),
                         st.lists(st.sampled_from(["log_odds.npy", "a.txt", "format_version.npy", "format_version"]), max_size=3,
                                  unique=True)
                         .map(_foreign_zip)),
       drop=st.lists(st.sampled_from(["format_version", "log_odds", "origin", "frame", "clamp_min"]), max_size=2))
def test_damaged_or_foreign_map_files_are_refused_naming_the_file(content, drop, workdir):
    tried()
    path = write(workdir / "damaged.npz", content)
    if drop and content == SAVED_MAP:
        with np.load(io.BytesIO(SAVED_MAP)) as archive:
            kept = {k: archive[k] for k in archive.files if k not in drop}
        with open(path, "wb") as f:
            np.savez(f, **kept)
    try:
        loaded = gridnav.load_map(path)
    except READ_ERRORS as exc:
        assert str(path) in str(exc), str(exc)
        return
    # What reads back is a whole valid map: a flipped byte inside a value may change the value only.
    assert loaded.grid.geometry.width >= 1 and loaded.grid.geometry.height >= 1
    assert loaded.grid.clamp_min <= loaded.grid.prior_log_odds <= loaded.grid.clamp_max




@settings(max_examples=200)
@given(which=st.sampled_from(["map", "scen", "carmen", "ros_yaml", "ros_image"]), data=st.data())
def test_truncated_or_mutated_real_files_are_read_or_refused(which, data, workdir):
    tried()
    if which == "map":
        source, read, name = DATA / "movingai" / "room-32-32-4.map", gridnav.read_movingai_map, "real.map"
    elif which == "scen":
        source, read, name = DATA / "movingai" / "room-32-32-4-even-1.scen", gridnav.read_movingai_scenario, "real.scen"
    elif which == "carmen":
        source, name = DATA / "carmen" / "intel-corrected.log.gz", "real.log.gz"

        def read(p):
            return list(gridnav.read_carmen_log(p))
    else:
        ros = sorted((DATA / "ros_maps").rglob("*.yaml"))[0]
        image = gridnav.formats.ros_map.image_path(ros, gridnav.formats.ros_map.read_ros_map_yaml(ros))
        yaml_text = ros.read_bytes() if which == "ros_yaml" else None
        source = ros if which == "ros_yaml" else image
        name = "real.yaml" if which == "ros_yaml" else image.name
        read = gridnav.read_ros_map
    content = source.read_bytes()
    if which == "carmen":  # the whole log is long: damage its first kilobytes, re-compressed or raw
        text = gzip.decompress(content)[:20_000]
        content = gzip.compress(data.draw(mutated(text)), mtime=0)
        if data.draw(st.booleans()):
            content = data.draw(mutated(content))
    else:
        content = data.draw(mutated(content))
    path = write(workdir / name, content)
    if which == "ros_image":
        doc = yaml.safe_load(ros.read_text())
        doc["image"] = name
        path = write(workdir / "real_image.yaml", yaml.safe_dump(doc).encode())
    elif which == "ros_yaml":
        image_name = yaml.safe_load(yaml_text)["image"]
        (workdir / image_name).write_bytes(image.read_bytes())
    try:
        read(path)
    except READ_ERRORS as exc:
        assert str(path) in str(exc), str(exc)
