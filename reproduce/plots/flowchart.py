#!/usr/bin/python3
"""Draws a flowchart (Figures 7 and 10) from a step description kept next to the code it
describes, so the figure shows what the package does, not what we remember of it.

    /usr/bin/python3 reproduce/plots/flowchart.py --description <flow.json> \
        --output-dir reproduce/output --stem fig07_bridge_objective_flowchart

Description format ("femdem-flowchart", version 1):
    {"format": "femdem-flowchart", "version": 1, "title": "...",
     "describes": "<path of the code file whose logic this is>",
     "steps": [{"id": "s", "kind": "start|process|decision|end", "text": "...",
                "code": "<optional: function that implements the step>"}, ...],
     "edges": [{"from": "s", "to": "t", "label": "<optional, e.g. yes/no>"}, ...]}
Exactly one start; every step reachable from it. Edges that go back to an earlier step (loops,
e.g. the next GA generation) are drawn on the left.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import textwrap

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

KINDS = ("start", "process", "decision", "end")
BOX_W, BOX_H, GAP_X, GAP_Y = 2.6, 0.8, 0.6, 0.55
WRAP = 26  # characters per line inside a box


def validate(desc: dict) -> list[str]:
    p = []
    if desc.get("format") != "femdem-flowchart" or desc.get("version") != 1:
        p.append("format/version must be 'femdem-flowchart' / 1")
    steps = desc.get("steps")
    edges = desc.get("edges")
    if not isinstance(steps, list) or not steps:
        return p + ["'steps' must be a non-empty list"]
    if not isinstance(edges, list):
        return p + ["'edges' must be a list"]
    ids = [s.get("id") for s in steps]
    if len(set(ids)) != len(ids):
        p.append("step ids must be unique")
    for s in steps:
        if s.get("kind") not in KINDS:
            p.append(f"step '{s.get('id')}': kind must be one of {KINDS}")
        if not s.get("text"):
            p.append(f"step '{s.get('id')}': 'text' missing")
    for e in edges:
        for end in ("from", "to"):
            if e.get(end) not in ids:
                p.append(f"edge {e}: unknown step '{e.get(end)}'")
    starts = [s["id"] for s in steps if s.get("kind") == "start"]
    if len(starts) != 1:
        p.append(f"exactly one start step required, found {len(starts)}")
    if not any(s.get("kind") == "end" for s in steps):
        p.append("at least one end step required")
    if not p:
        reached, todo = set(), [starts[0]]
        while todo:
            n = todo.pop()
            if n not in reached:
                reached.add(n)
                todo += [e["to"] for e in edges if e["from"] == n]
        for i in ids:
            if i not in reached:
                p.append(f"step '{i}' is not reachable from the start")
    return p


def layout(desc: dict):
    """Ranks by longest path from the start over forward edges; back edges found by DFS."""
    steps = desc["steps"]
    order = {s["id"]: k for k, s in enumerate(steps)}
    out = {s["id"]: [] for s in steps}
    for e in desc["edges"]:
        out[e["from"]].append(e["to"])
    start = next(s["id"] for s in steps if s["kind"] == "start")
    back, state = set(), {}

    def dfs(n):
        state[n] = 1
        for m in sorted(out[n], key=order.get):
            if state.get(m) == 1:
                back.add((n, m))
            elif m not in state:
                dfs(m)
        state[n] = 2

    dfs(start)
    rank = {start: 0}
    changed = True
    while changed:
        changed = False
        for e in desc["edges"]:
            a, b = e["from"], e["to"]
            if (a, b) in back or a not in rank:
                continue
            if rank.get(b, -1) < rank[a] + 1:
                rank[b] = rank[a] + 1
                changed = True
    rows: dict[int, list[str]] = {}
    for sid in sorted(rank, key=order.get):
        rows.setdefault(rank[sid], []).append(sid)
    width = max(len(r) for r in rows.values())
    pos = {}
    for r, members in rows.items():
        x0 = -(len(members) - 1) * (BOX_W + GAP_X) / 2
        for k, sid in enumerate(members):
            pos[sid] = (x0 + k * (BOX_W + GAP_X), -r * (BOX_H + GAP_Y))
    return pos, back, width, len(rows)


def draw(desc: dict, output_dir: str, stem: str) -> list[str]:
    import plot_style as ps  # matplotlib is loaded only to draw (validation stays fast)
    from matplotlib.patches import FancyBboxPatch, Polygon
    pos, back, width, nrows = layout(desc)
    fig, ax = ps.new_figure(size=(1.2 + width * 1.9, 0.6 + nrows * 0.75))
    ax.set_axis_off()
    ax.grid(False)
    for s in desc["steps"]:
        x, y = pos[s["id"]]
        # A text of more than 3 lines gets a smaller font (and proportionally longer lines), so
        # that it stays inside its box.
        fontsize = 6.0
        text = "\n".join(textwrap.wrap(s["text"], WRAP))
        if text.count("\n") >= 3:
            fontsize = 5.0
            text = "\n".join(textwrap.wrap(s["text"], int(WRAP * 6 / fontsize)))
        if s["kind"] == "decision":
            ax.add_patch(Polygon([(x - BOX_W / 2, y), (x, y + BOX_H / 2), (x + BOX_W / 2, y),
                                  (x, y - BOX_H / 2)], closed=True, facecolor="#fff5d6",
                                 edgecolor="black", linewidth=0.8))
        else:
            pad = 0.25 if s["kind"] in ("start", "end") else 0.06
            face = "#d8ecf8" if s["kind"] in ("start", "end") else "white"
            ax.add_patch(FancyBboxPatch((x - BOX_W / 2 + pad, y - BOX_H / 2 + pad),
                                        BOX_W - 2 * pad, BOX_H - 2 * pad,
                                        boxstyle=f"round,pad={pad}", facecolor=face,
                                        edgecolor="black", linewidth=0.8))
        ax.text(x, y, text, ha="center", va="center", fontsize=fontsize)
    left = min(x for x, _ in pos.values()) - BOX_W / 2
    arrow = dict(arrowstyle="-|>", color="black", linewidth=0.7, shrinkA=0, shrinkB=0)
    n_back = 0
    for e in desc["edges"]:
        (x1, y1), (x2, y2) = pos[e["from"]], pos[e["to"]]
        if (e["from"], e["to"]) in back:
            # Loop back: out of the left side, up along a lane left of all boxes, back in.
            lane = left - 0.3 - 0.2 * n_back
            n_back += 1
            ax.plot([x1 - BOX_W / 2, lane, lane], [y1, y1, y2], color="black", linewidth=0.7)
            ax.annotate("", xy=(x2 - BOX_W / 2, y2), xytext=(lane, y2), arrowprops=arrow)
            xy_label = (lane - 0.05, (y1 + y2) / 2)
        else:
            ax.annotate("", xy=(x2, y2 + BOX_H / 2), xytext=(x1, y1 - BOX_H / 2),
                        arrowprops=arrow)
            xy_label = ((x1 + x2) / 2 + 0.08, (y1 + y2) / 2)
        if e.get("label"):
            looped = (e["from"], e["to"]) in back
            ax.text(*xy_label, e["label"], fontsize=6, ha="right" if looped else "left",
                    va="center", style="italic", rotation=90 if looped else 0)
    left -= 0.2 * n_back
    xs = [x for x, _ in pos.values()]
    ys = [y for _, y in pos.values()]
    ax.set_xlim(left - 0.5, max(xs) + BOX_W / 2 + 0.2)
    ax.set_ylim(min(ys) - BOX_H, max(ys) + BOX_H)
    ax.set_aspect("equal")
    title = desc.get("title", "")
    if desc.get("describes"):
        title += f"\n(drawn from {desc['describes']})"
    ax.set_title(title, fontsize=8)
    return ps.save(fig, output_dir, stem)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--description", required=True)
    ap.add_argument("--output-dir", required=True)
    ap.add_argument("--stem", required=True)
    args = ap.parse_args(argv)
    try:
        with open(args.description, encoding="utf-8") as f:
            desc = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        print(f"flowchart: cannot read {args.description}: {e}", file=sys.stderr)
        return 2
    problems = validate(desc)
    if problems:
        for p in problems:
            print(f"flowchart: {args.description}: {p}", file=sys.stderr)
        return 2
    for p in draw(desc, args.output_dir, args.stem):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
