#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Prints the rounds of a run's mesh adaptation ([mesh.adapt]): nodes, the
compared currents at each adapt point and the change since the previous
round. Usage: bench/adapt/print_rounds.py DIR [CONTACT]"""
import json
import sys


def main():
    report = json.load(open(sys.argv[1] + "/run_report.json"))
    adapt = report["adapt"]
    contacts = [sys.argv[2]] if len(sys.argv) > 2 else report["contacts"]
    print(f"stopped: {adapt['stopped']}, final round {adapt['final_round']}")
    for r in adapt["rounds"]:
        change = "-" if r["change"] is None else f"{100 * r['change']:.3g}%"
        currents = "; ".join(
            " ".join(f"I({c})={p['currents_A'][c]:.6g}" for c in contacts)
            for p in r["points"])
        print(f"round {r['round']}: {r['nodes']} nodes, change {change}, "
              f"{r['seconds']:.1f} s: {currents}")


if __name__ == "__main__":
    main()
