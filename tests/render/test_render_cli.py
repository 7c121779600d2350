"""``s25d render``: headless PNGs of a model, normal maps, one effect everywhere, clear errors."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from s25d.cli.main import main
from s25d.io.archive import load_document, save_document
from s25d.resources import sample
from tubes import tube_document, tubes

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def bunny(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("model") / "bunny.s25d"
    path.write_bytes(sample("bunny.s25d").read_bytes())
    return str(path)


def read(path) -> np.ndarray:
    with Image.open(path) as image:
        assert image.mode == "RGBA"
        return np.asarray(image)


def test_render_writes_a_framed_png_of_the_model(gl, bunny, tmp_path, capsys):
    out = tmp_path / "bunny.png"
    assert main(["render", bunny, "--size", "320x240", "--yaw", "30", "--pitch", "10", "-o", str(out)]) == 0
    image = read(out)
    assert image.shape == (240, 320, 4)
    alpha = image[..., 3]
    assert alpha.mean() > 20, "the model is in the picture"
    assert alpha[0].max() == 0 and alpha[-1].max() == 0 and alpha[:, 0].max() == 0, "with a margin"
    assert "wrote" in capsys.readouterr().out


def test_render_normals_uses_the_normal_map_encoding(gl, bunny, tmp_path):
    out = tmp_path / "normals.png"
    assert main(["render", bunny, "--size", "240x180", "--normals", "-o", str(out)]) == 0
    image = read(out).astype(float)
    solid = image[..., 3] == 255
    n = image[solid][:, :3] / 255.0 * 2.0 - 1.0
    unit = np.abs(np.linalg.norm(n, axis=1) - 1.0) < 0.03
    assert unit.mean() > 0.9, "unit normals, n*0.5+0.5 (blends only where parts overlap at edges)"
    assert n[:, 2].min() > -0.05, "facing the viewer"
    assert np.all(image[image[..., 3] == 0][:, :3] == 0)


def test_render_normal_field_overrides_the_files_choice_for_one_render(gl, tmp_path):
    tight_c = tubes()[3]
    files = {}
    for field in ("paper", "shape-aware"):
        files[field] = tmp_path / f"{field}.s25d"
        save_document(tube_document(tight_c, field), files[field])

    def render(model, *extra):
        out = tmp_path / f"{model.stem}{'-'.join(extra)}.png"
        assert main(["render", str(model), "--size", "200x200", "--normals", *extra, "-o", str(out)]) == 0
        return read(out)

    paper, shape_aware = render(files["paper"]), render(files["shape-aware"])
    assert not np.array_equal(paper, shape_aware), "the file's choice is used"
    assert np.array_equal(render(files["paper"], "--normal-field", "shape-aware"), shape_aware)
    assert np.array_equal(render(files["shape-aware"], "--normal-field", "paper"), paper)
    assert load_document(files["paper"]).parts[0].normal_field == "paper", "the file is left as it was"


def test_render_effect_everywhere_changes_the_picture(gl, bunny, tmp_path):
    plain, phong = tmp_path / "plain.png", tmp_path / "phong.png"
    assert main(["render", bunny, "--size", "160x120", "-o", str(plain)]) == 0
    assert main(["render", bunny, "--size", "160x120", "--effect", "s25d.solid", "-o", str(phong)]) == 0
    a, b = read(plain), read(phong)
    assert np.array_equal(a[..., 3] > 128, b[..., 3] > 128) or np.mean((a[..., 3] > 128) != (b[..., 3] > 128)) < 0.01
    assert np.abs(a.astype(int) - b.astype(int))[..., :3].mean() > 2.0


@pytest.mark.parametrize(
    "args, message",
    [
        (["--effect", "nobody.nothing"], "s25d: --effect: no installed effect 'nobody.nothing'"),
        (["--pitch", "120"], "s25d render: argument --pitch: '120' is outside -90..90 degrees (see s25d render --help)"),
        (["--samples", "99"], "s25d render: argument --samples: '99': use 1 (none), 4, 9 or 16 samples per pixel"),
        (["--normal-field", "teddy"], "s25d render: argument --normal-field: invalid choice: 'teddy'"),
    ],
)
def test_render_errors_are_one_line(gl, bunny, tmp_path, capsys, args, message):
    try:
        code = main(["render", bunny, *args, "-o", str(tmp_path / "x.png")])
    except SystemExit as exit_info:  # argparse refuses the option itself
        code = exit_info.code
    assert code == 1
    err = capsys.readouterr().err
    assert err.strip().startswith(message) and len(err.strip().splitlines()) == 1


def test_render_of_a_missing_file_names_it(gl, tmp_path, capsys):
    missing = tmp_path / "none.s25d"
    assert main(["render", str(missing), "-o", str(tmp_path / "x.png")]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("s25d: ") and "none.s25d" in err and "\n" not in err
