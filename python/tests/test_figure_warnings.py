"""A figure's text that cannot fit is cut with a warning in Python too, as the CLI warns."""
import warnings

import psoplan


def test_a_title_too_long_for_the_page_warns():
    world = psoplan.World(["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"], robot_radius=0.2)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        world.svg(title="a title far too long for one page " * 40)
    assert any(issubclass(w.category, psoplan.InputWarning) and "title" in str(w.message) for w in seen), \
        [str(w.message) for w in seen]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a title that fits: no warning
        world.svg(title="env1")


def test_a_cspace_grown_by_the_64gon_warns_in_cspace_wkt_and_svg():
    # edges of 1e4 and 2.2e-9: beyond the exact curve offset's reach (issue 32), so the polygon's
    # C-space is drawn grown by the 64-gon, and both the WKT and the figure say so
    world = psoplan.World(["POLYGON((0 0, 10000 1, 1e-09 2e-09, 0 0))"], robot_radius=0.2)
    for draw in (world.cspace_wkt, world.svg):
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            draw()
        assert any(issubclass(w.category, psoplan.InputWarning) and "obstacle 0" in str(w.message)
                   and "64-gon" in str(w.message) for w in seen), [str(w.message) for w in seen]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert "C-space: obstacle 0" in world.svg()
    ordinary = psoplan.World(["POLYGON((0 0, 100000 0, 0 1, 0 0))"], robot_radius=0.2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a long thin triangle: drawn by the disk, no warning
        assert ordinary.cspace_wkt().startswith("MULTISURFACE(CURVEPOLYGON(")
