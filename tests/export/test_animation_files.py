"""GIF, APNG and PNG-sequence writing: frames, timing, loop and transparency survive a read back."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image, ImageSequence

from s25d.export.animation import AnimationWriteError, AnimationWriter, format_for_path, sequence_frame_path
from s25d.export.turntable import TurntableOptions, over_background, render_turntable
from synthetic_frames import SyntheticFrames


def frames(count: int = 6) -> list[np.ndarray]:
    source = SyntheticFrames(32, 24)
    return [source.render(0, 360 * i / count, i / 12, "color") for i in range(count)]


def test_output_name_picks_the_format():
    assert format_for_path("a/turn.gif") == "gif"
    assert format_for_path("turn.apng") == "apng" and format_for_path("turn.PNG") == "apng"
    assert format_for_path("f/turn_{frame:04d}.png") == "png" and format_for_path("turn_%03d.png") == "png"
    assert sequence_frame_path("t_%03d.png", 7).name == "t_007.png"
    assert sequence_frame_path("t_{frame:04d}.png", 7).name == "t_0007.png"
    with pytest.raises(AnimationWriteError, match="turn.mp4: unknown animation type .mp4"):
        format_for_path("turn.mp4")


def test_apng_keeps_every_frame_exactly_with_straight_alpha(tmp_path):
    images = frames()
    writer = AnimationWriter(tmp_path / "turn.apng", fps=12)
    for image in images:
        writer.add(image)
    assert writer.close() == [tmp_path / "turn.apng"]
    with Image.open(tmp_path / "turn.apng") as apng:
        assert apng.n_frames == len(images) and apng.info.get("loop") == 0
        for index, frame in enumerate(ImageSequence.Iterator(apng)):
            assert np.array_equal(np.asarray(frame.convert("RGBA")), images[index])
            assert frame.info["duration"] == pytest.approx(1000 / 12, abs=1)


def test_gif_loops_with_transparency_and_opaque_pixels_on_the_matte(tmp_path):
    images = frames()
    writer = AnimationWriter(tmp_path / "turn.gif", fps=10, matte=(0, 0, 255))
    for image in images:
        writer.add(image)
    writer.close()
    with Image.open(tmp_path / "turn.gif") as gif:
        assert gif.n_frames == len(images) and gif.info.get("loop") == 0
        for index, frame in enumerate(ImageSequence.Iterator(gif)):
            assert frame.info["duration"] == 100
            rgba = np.asarray(frame.convert("RGBA"))
            alpha = images[index][..., 3]
            assert (rgba[alpha == 0, 3] == 0).all()
            opaque = alpha == 255
            assert (rgba[opaque, 3] == 255).all()
            assert np.abs(rgba[opaque, :3].astype(int) - images[index][opaque, :3]).max() <= 8


def test_png_sequence_writes_numbered_frames(tmp_path):
    images = frames(3)
    writer = AnimationWriter(str(tmp_path / "seq_{frame:03d}.png"), fps=24)
    for image in images:
        writer.add(image)
    paths = writer.close()
    assert [p.name for p in paths] == ["seq_000.png", "seq_001.png", "seq_002.png"]
    for path, image in zip(paths, images):
        assert np.array_equal(np.asarray(Image.open(path)), image)


def test_missing_folder_is_a_clear_error(tmp_path):
    writer = AnimationWriter(tmp_path / "nowhere" / "turn.gif", fps=12)
    writer.add(frames(1)[0])
    with pytest.raises(AnimationWriteError, match="does not exist"):
        writer.close()


def test_turntable_turns_once_at_the_requested_pitch_and_time(tmp_path):
    source = SyntheticFrames(32, 24)
    options = TurntableOptions(frames=8, pitch=15, fps=8, width=32, height=24)
    seen = []
    result = render_turntable(None, tmp_path / "t.apng", options, progress=lambda d, t: seen.append(d) or True, source=source)
    assert result.files == [tmp_path / "t.apng"] and seen == list(range(1, 9))
    assert [call[1] for call in source.calls] == [0, 45, 90, 135, 180, 225, 270, 315]
    assert {call[0] for call in source.calls} == {15} and [call[2] for call in source.calls][:3] == [0, 0.125, 0.25]
    with Image.open(tmp_path / "t.apng") as apng:
        assert apng.n_frames == 8


def test_cancelled_png_sequence_leaves_no_frames(tmp_path):
    options = TurntableOptions(frames=6, width=32, height=24)
    result = render_turntable(None, str(tmp_path / "f_{frame:02d}.png"), options, progress=lambda d, t: d < 2,
                              source=SyntheticFrames(32, 24))
    assert result.cancelled and list(tmp_path.iterdir()) == []


def test_background_composites_straight_alpha():
    frame = np.array([[[255, 0, 0, 128], [0, 0, 0, 0]]], np.uint8)
    out = over_background(frame, (0.0, 0.0, 1.0, 1.0))
    assert out[0, 0, 3] == 255 and abs(int(out[0, 0, 0]) - 128) <= 1 and abs(int(out[0, 0, 2]) - 127) <= 1
    assert list(out[0, 1]) == [0, 0, 255, 255]


def test_unwritable_output_is_a_one_line_error(tmp_path):
    from s25d.export.animation import write_png

    (tmp_path / "taken.png").mkdir()  # a folder where the file should go
    with pytest.raises(AnimationWriteError, match=r"taken\.png: cannot write"):
        write_png(tmp_path / "taken.png", frames(1)[0])
    assert not (tmp_path / "taken.png.tmp").exists()


def test_turntable_command_parses_colours_and_output_names(tmp_path):
    import argparse

    from s25d.cli.turntable import color, output_pattern
    from s25d.errors import S25DError

    assert color("#ff8000") == (1.0, pytest.approx(128 / 255), 0.0, 1.0)
    assert color("#00000080")[3] == pytest.approx(128 / 255)
    assert color("transparent") == (0.0, 0.0, 0.0, 0.0) and color("model") is None
    with pytest.raises(argparse.ArgumentTypeError, match="#rrggbb"):
        color("orange")
    folder = tmp_path / "out"
    assert output_pattern(f"{folder}/", "png", ["a", "b"]) == str(folder / "{name}_{frame:04d}.png")
    assert folder.is_dir()
    assert output_pattern(str(tmp_path / "{name}.gif"), "gif", ["a", "b"]).endswith("{name}.gif")
    with pytest.raises(S25DError, match="several models"):
        output_pattern(str(tmp_path / "one.gif"), "gif", ["a", "b"])
