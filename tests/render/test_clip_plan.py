"""The CPU side of clipping (render/cpu/clip_plan.py): chains, fans, the clip edge's fringe, runs."""
from __future__ import annotations

import numpy as np

from render_shapes import circle, shape, view
from s25d.model.document import Clip
from s25d.render.cpu.batches import group_parts
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.frame import ShapePlan, build_frame

CAM = Camera((0.0, 0.0), 1.0, 400, 400)
SOLID = ShapePlan(False, (1.0, 1.0, 1.0, 1.0))


def frame_of(*shapes):
    return build_frame(view(*shapes), CAM, [SOLID] * len(shapes))


def test_a_chain_is_folded_from_its_end_and_absent_parts_have_no_fans():
    head = shape("head", circle(0, 0, 100))
    eye = shape("eye", circle(60, 0, 30), clip=Clip("head"))
    pupil = shape("pupil", circle(70, 0, 10), clip=Clip("eye", "outside"))
    lost = shape("lost", circle(-50, 0, 10), clip=Clip("gone"))
    frame = frame_of(head, eye, pupil, lost)
    by_id = {part.shape.part_id: part for part in frame.parts}
    assert by_id["head"].clip is None
    eye_clip, pupil_clip, lost_clip = by_id["eye"].clip, by_id["pupil"].clip, by_id["lost"].clip
    assert [s.mode for s in eye_clip.steps] == ["inside"] and eye_clip.steps[0].fan == by_id["head"].fan
    assert [s.mode for s in pupil_clip.steps] == ["inside", "outside"] and pupil_clip.nested
    assert pupil_clip.steps[0].fan == by_id["head"].fan
    assert lost_clip.steps[0].fan == (0, 0) and lost_clip.fringe == (0, 0)


def test_outside_steps_use_fans_moved_outward():
    head = shape("head", circle(0, 0, 100))
    hole = shape("hole", circle(0, 0, 40), clip=Clip("head", "outside"))
    frame = frame_of(head, hole)
    head_part, hole_part = frame.parts
    fan = hole_part.clip.steps[0].fan
    inset = frame.fan_vertices[head_part.fan[0] + 1:head_part.fan[0] + head_part.fan[1]]
    outset = frame.fan_vertices[fan[0] + 1:fan[0] + fan[1]]
    centre = np.array([CAM.width / 2, CAM.height / 2])
    assert np.hypot(*(outset - centre).T).mean() > np.hypot(*(inset - centre).T).mean() + 0.9


def test_the_clip_edge_fringe_runs_only_near_the_part():
    head = shape("head", circle(0, 0, 150))
    eye = shape("eye", circle(140, 0, 20), clip=Clip("head"))
    frame = frame_of(head, eye)
    eye_part = frame.parts[1]
    first, count = eye_part.clip.fringe
    assert 0 < count
    points = frame.fringe_vertices[first:first + count, :2]
    x0, y0, x1, y1 = eye_part.rect_px
    assert (points[:, 0] > x0 - 10).all() and (points[:, 1] > y0 - 10).all() and (points[:, 1] < y1 + 10).all()


def test_consecutive_parts_of_one_chain_share_a_run_and_others_do_not():
    head = shape("head", circle(0, 0, 150))
    on_edge = [shape(f"e{i}", circle(150 * np.cos(a), 150 * np.sin(a), 10), clip=Clip("head"))
               for i, a in enumerate((0.3, 1.2, 2.0))]
    hole = shape("x", circle(0, -150, 10), clip=Clip("head", "outside"))
    frame = frame_of(head, *on_edge, hole)
    clips = [part.clip for part in frame.parts[1:]]
    # The first run is drawn right after its clip part, whose cover builds its region.
    assert frame.parts[0].keeps_clip and clips[0].built_by == 0
    assert [(c.builds, c.clears) for c in clips] == [(False, False), (False, False), (False, True), (True, True)]
    assert len({c.region_first for c in clips[:3]}) == 1 and clips[3].region_first != clips[0].region_first
    batches = group_parts(frame.parts, [None] * len(frame.parts))
    assert [len(batch.parts) for batch in batches] == [1, 3, 1]
    assert batches[1].clip_fringe[1] == sum(c.fringe[1] for c in clips[:3]) > 0


def test_a_clip_that_cannot_cut_the_part_is_left_out():
    head = shape("head", circle(0, 0, 150))
    parts = [
        shape("inside", circle(0, 0, 20), clip=Clip("head")),  # wholly inside: no effect
        shape("outside", circle(0, 0, 20), clip=Clip("head", "outside")),  # wholly hidden: kept
        shape("far", circle(175, 0, 5), clip=Clip("head", "outside")),  # wholly outside: no effect
        shape("far-in", circle(175, 0, 5), clip=Clip("head")),  # wholly outside, inside clip: kept
        shape("deep", circle(0, 0, 5), clip=Clip("inside")),  # inside inside the head: no effect
        shape("gone", circle(10, 0, 5), clip=Clip("nothing")),  # absent clip part: kept (hidden)
    ]
    frame = frame_of(head, *parts)
    clipped = {part.shape.part_id for part in frame.parts if part.clip is not None}
    assert clipped == {"outside", "far-in", "gone"}


def test_a_part_clipped_to_itself_is_drawn_unclipped():
    frame = frame_of(shape("a", circle(0, 0, 50), clip=Clip("a")))
    assert frame.parts[0].clip is None


def test_the_clip_part_builds_the_region_of_the_next_run_inside_it_only():
    head = shape("head", circle(0, 0, 150))
    nose = shape("nose", circle(0, 0, 30))  # drawn between the head and the run: it keeps the bit
    eye = shape("eye", circle(150, 0, 10), clip=Clip("head"))
    hole = shape("hole", circle(-150, 0, 10), clip=Clip("head", "outside"))  # outside: its own fans
    frame = frame_of(head, nose, eye, hole)
    parts = {part.shape.part_id: part for part in frame.parts}
    assert parts["head"].keeps_clip and parts["eye"].clip.built_by == 0 and not parts["eye"].clip.builds
    assert parts["hole"].clip.built_by is None and parts["hole"].clip.builds
    assert not parts["nose"].keeps_clip
    batches = group_parts(frame.parts, [None] * len(frame.parts))
    assert batches[0].parts == [parts["head"]]  # alone in its batch: its cover draws only it

    behind = frame_of(shape("eye", circle(150, 0, 10), clip=Clip("head")), head)  # clipped part drawn first
    assert behind.parts[0].clip.builds and behind.parts[0].clip.built_by is None
    assert not any(part.keeps_clip for part in behind.parts)

    between = frame_of(head, shape("cheek", circle(150, 20, 10), clip=Clip("head")), nose, eye)
    runs = [part.clip for part in between.parts if part.clip is not None]
    assert runs[0].built_by == 0 and runs[0].holds and not runs[0].clears  # it leaves the region
    assert runs[1].built_by is None and not runs[1].builds and runs[1].clears  # the next run takes it

    other = shape("other", circle(0, 40, 10), clip=Clip("nose"))  # another chain's run between them
    apart = frame_of(head, shape("cheek", circle(150, 20, 10), clip=Clip("head")), nose, other, eye)
    runs = {part.shape.part_id: part.clip for part in apart.parts if part.clip is not None}
    assert runs["cheek"].clears and not runs["cheek"].holds and runs["eye"].builds


def test_a_part_clipped_inside_an_opaque_part_drawn_in_front_of_it_is_not_drawn():
    """The far cheek as the head turns away: drawn before the head and only inside it, it cannot
    be seen where the head is opaque, so it is left out of the frame; whenever the head may let
    it through, or it is drawn in front of the head or outside it, it is drawn."""
    opaque, unknown = ShapePlan(False, (1.0, 1.0, 1.0, 1.0), opaque=True), ShapePlan(True, (1.0, 1.0, 1.0, 1.0))
    inside = Clip("head")

    def drawn(cheek_clip=inside, head_plan=opaque, head_opacity=1.0, cheek_first=True):
        cheek = shape("cheek", circle(80, 0, 30), clip=cheek_clip)
        head = shape("head", circle(0, 0, 100), opacity=head_opacity)
        shapes = (cheek, head) if cheek_first else (head, cheek)
        plans = [opaque, head_plan] if cheek_first else [head_plan, opaque]
        return [part.shape.part_id for part in build_frame(view(*shapes), CAM, plans).parts]

    assert drawn() == ["head"]
    assert drawn(head_plan=unknown) == ["cheek", "head"]  # an effect that does not say its alpha
    assert drawn(head_plan=ShapePlan(False, (1.0, 1.0, 1.0, 0.5), opaque=False)) == ["cheek", "head"]
    assert drawn(head_opacity=0.6) == ["cheek", "head"]  # the head fading between key views
    assert drawn(cheek_clip=Clip("head", "outside")) == ["cheek", "head"]
    assert drawn(cheek_first=False) == ["head", "cheek"]
    assert drawn(cheek_clip=None) == ["cheek", "head"]
