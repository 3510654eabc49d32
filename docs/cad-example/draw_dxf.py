#!/usr/bin/env python3
"""Draws a DXF drawing's model space to a PNG, for the README (ezdxf + matplotlib: Debian
python3-ezdxf, python3-matplotlib). Usage: draw_dxf.py DRAWING.dxf OUT.png [HIDDEN_LAYER...]
"""

import sys

import matplotlib

matplotlib.use("Agg")
import ezdxf  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from ezdxf.addons.drawing import Frontend, RenderContext  # noqa: E402
from ezdxf.addons.drawing.matplotlib import MatplotlibBackend  # noqa: E402
from ezdxf.addons.drawing.properties import LayoutProperties  # noqa: E402

drawing, out, hidden = sys.argv[1], sys.argv[2], set(sys.argv[3:])
doc = ezdxf.readfile(drawing)
msp = doc.modelspace()
fig = plt.figure(figsize=(6.5, 4.2))
ax = fig.add_axes([0.01, 0.01, 0.98, 0.98])
props = LayoutProperties.from_layout(msp)
props.set_colors("#ffffff")
Frontend(RenderContext(doc), MatplotlibBackend(ax)).draw_layout(
    msp, finalize=True, layout_properties=props, filter_func=lambda e: e.dxf.layer not in hidden)
ax.set_xlim(-600, 10600)  # the building, in millimetres, with a margin
ax.set_ylim(-600, 6600)
fig.savefig(out, dpi=100, facecolor="white")
