"""Pictures of a world: the seed's ASCII grid, or an RGB array (the guide grey, the
scouts in distinct colours, treats green, goals outlined)."""
import numpy as np

_CELL = 24
_SCOUT_COLOURS = [(31, 119, 180), (214, 39, 40), (148, 103, 189), (255, 127, 14), (23, 190, 207),
                  (227, 119, 194), (140, 86, 75), (188, 189, 34)]


def draw(session, env, mode):
    if mode == "ansi":
        return session.render(env)
    if mode != "rgb_array":
        raise ValueError(f"render mode: {mode!r} (ansi or rgb_array)")
    scene = session.scene(env)
    k = scene["grid"]
    image = np.full((k * _CELL, k * _CELL, 3), 255, dtype=np.uint8)
    image[::_CELL, :] = image[:, ::_CELL] = 210  # grid lines

    def fill(cell, colour, inset):
        r, c = cell
        image[r * _CELL + inset:(r + 1) * _CELL - inset, c * _CELL + inset:(c + 1) * _CELL - inset] = colour

    spread = scene["scenario"] == "spread"
    for item in scene["items"]:
        fill(item, (44, 160, 44), 2 if spread else 7)
        if spread:
            fill(item, (255, 255, 255), 5)
    fill(scene["guide"], (127, 127, 127), 3)
    for i, scout in enumerate(scene["scouts"]):
        fill(scout, _SCOUT_COLOURS[i % len(_SCOUT_COLOURS)], 6)
    return image
