#!/usr/bin/env python3
"""Draws docs/images/layers.svg, the picture of ReconSim's layers in
docs/architecture.md: one box a library, an arrow for each "may use". Run it from
the checkout after a change of the layers: python3 docs/tools/layers_diagram.py"""

import pathlib

# (name, what it holds, column, row): rows run from the top (programs) down.
BOXES = [
    ("app/cli", "command line (CLI11)", 0, 0),
    ("app/gui", "main window, documents, host logic", 1, 0),
    ("plugins/*", "tools: viewer, editors, plot maker, ...", 2, 0),
    ("core/render/lua", "Lua pictures: rs.render, rs.plot", 0, 1),
    ("app/common", "resource folders, plugin registry", 1, 1),
    ("app/sdk", "reconsim_sdk: the one shared library", 2, 1),
    ("core/render", "VTK scene, images, plots, bone cut", 0, 2),
    ("core/geometry", "VTK: surrogate bones", 1, 2),
    ("core/script", "Lua 5.4 API, sandbox, rs.motion", 2, 2),
    ("core/plot", "curves of a plot, motions", 0, 3),
    ("core/io", "SIMM and OpenSim files", 1, 3),
    ("core/surgery", "operations, undo, procedures", 2, 3),
    ("core/model", "model and evaluation: Eigen only", 1, 4),
]
# Who may use whom (the arrow points at what is used); the core's order is the
# same as the libraries' link lines in core/CMakeLists.txt. app/cli and app/sdk use
# every core library; one arrow each into core stands for that (the NOTE).
USES = [
    ("app/cli", "core/render/lua"), ("app/gui", "core/render/lua"),
    ("core/render/lua", "core/render"), ("core/render/lua", "core/script"),
    ("app/cli", "app/common"), ("app/gui", "app/common"), ("app/common", "app/sdk"),
    ("app/gui", "app/sdk"), ("plugins/*", "app/sdk"),
    ("app/sdk", "core/render"), ("app/sdk", "core/script"),
    ("core/render", "core/plot"), ("core/render", "core/surgery"),
    ("core/geometry", "core/io"), ("core/script", "core/surgery"), ("core/script", "core/io"),
    ("core/script", "core/plot"),
    ("core/plot", "core/io"), ("core/surgery", "core/model"), ("core/io", "core/model"),
    ("core/plot", "core/model"),
]
W, H, GAP_X, GAP_Y, MARGIN = 280, 60, 40, 45, 20
NOTE = "app/cli and app/sdk may use every core library; arrows point at what is used"


def centre(box):
    _, _, col, row = box
    return (MARGIN + col * (W + GAP_X) + W / 2, MARGIN + row * (H + GAP_Y) + H / 2)


def main():
    by_name = {b[0]: b for b in BOXES}
    width = MARGIN * 2 + 3 * W + 2 * GAP_X
    height = MARGIN * 3 + 5 * H + 4 * GAP_Y
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="13">',
           '<defs><marker id="a" markerWidth="8" markerHeight="8" refX="7" refY="4" '
           'orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="#555"/></marker></defs>',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    for user, used in USES:
        (x1, y1), (x2, y2) = centre(by_name[user]), centre(by_name[used])
        if by_name[user][3] == by_name[used][3]:  # the same row: side to side
            step = W / 2 if x2 > x1 else -W / 2
            x1, x2 = x1 + step, x2 - step
        else:
            y1 += H / 2
            y2 -= H / 2
        out.append(f'<line x1="{x1:.0f}" y1="{y1:.0f}" x2="{x2:.0f}" y2="{y2:.0f}" '
                   'stroke="#555" stroke-width="1.2" marker-end="url(#a)"/>')
    for name, what, col, row in BOXES:
        x, y = MARGIN + col * (W + GAP_X), MARGIN + row * (H + GAP_Y)
        fill = "#e8f0fb" if name.startswith("core") else "#fbf1e3"
        out.append(f'<rect x="{x}" y="{y}" width="{W}" height="{H}" rx="6" fill="{fill}" '
                   'stroke="#345"/>')
        out.append(f'<text x="{x + W / 2}" y="{y + 24}" text-anchor="middle" '
                   f'font-weight="bold">{name}</text>')
        out.append(f'<text x="{x + W / 2}" y="{y + 44}" text-anchor="middle">{what}</text>')
    out.append(f'<text x="{MARGIN}" y="{height - MARGIN}" fill="#345">{NOTE}</text>')
    out.append("</svg>")
    target = pathlib.Path(__file__).resolve().parent.parent / "images" / "layers.svg"
    target.write_text("\n".join(out) + "\n")
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
