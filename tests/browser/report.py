#!/usr/bin/env python3
"""The conformance report in a real browser (docs/conformance.md, "Reports"; label browser).

Runs the default suite on llvmpipe, on softpipe against its fails list, and on llvmpipe under the seeded
fault block-bit (tests/fault/gl_faults.cpp), combines the three with `pvtc report`, opens the page in
headless Chromium through Selenium and asserts what a person relies on: no console errors or warnings;
every image loaded; no network request (the page works offline, from a CI artefact); a summary matrix with a
row per format and data set and a column per run whose counts equal the runs' JUnit files; failing cases
first, each with its first differing stage, its worst pixel and, for a compressed frame, the `pvtc block`
command of the block at fault and its per-block error map; every in-page link resolving; no sideways overflow
at 1280 and 390 pixels (tables scroll inside their own box); verdicts written as words, not colours alone.

Then it damages copies of the page (a broken image, a matrix without its last column, a remote image) and
requires each check to catch its damage, so the checks can fail. With PVTC_SCREENSHOT_DIR set it also writes
the screenshots docs/conformance.md shows (scripts/conform-report-screenshot.sh sets it).

Usage: report.py PATH/TO/pvtc PATH/TO/libpvtc_gl_faults.so PATH/TO/fails-list
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

VERDICT_WORDS = {"bit-exact": "bit-exact", "within-bounds": "within bounds", "known-defect": "known defect",
                 "failed": "failed"}
SEVERITY = {"failed": 3, "known-defect": 2, "within-bounds": 1, "bit-exact": 0}


def run(cmd, ok=(0,), env=None):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=dict(os.environ, **(env or {})))
    if p.returncode not in ok:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return p


def browser(work):
    opts = webdriver.ChromeOptions()
    # Chromium as this machine runs it headless (the environment's notes): no sandbox as root, and none of
    # its own network traffic (updates, sync, safe browsing) that the closed network would refuse.
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--disable-dev-shm-usage", "--hide-scrollbars", "--user-data-dir=" + os.path.join(work, "chrome")):
        opts.add_argument(a)
    opts.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"), options=opts)


def matrix_row(case):
    """The summary matrix's row of a case, as conform/report_html.cpp names it."""
    if case["kind"] == "probe":
        return ("probe", "stage probes")
    f = case["frame"]
    fmt = f["format"] + ("-thesis" if f["format"] == "epvtc" and f["ccc"] == "thesis" else "")
    return (fmt, f"{f['dataset']} {'x'.join(str(v) for v in f['size'])}")


def junit_counts(path):
    """Cases run, and of them failing (a failure, or an expected failure), from one run's junit.xml."""
    ran = failing = 0
    for tc in ET.parse(path).getroot().iter("testcase"):
        skipped = tc.find("skipped")
        if skipped is not None and skipped.get("type") != "expected-failure":
            continue  # not for the driver model: not run
        ran += 1
        failing += tc.find("failure") is not None or skipped is not None
    return ran, failing


def check_page(d, page, runs):
    """Every check on one page; returns the problems found (empty: the page is as it must be)."""
    problems = []
    d.get_log("browser")  # forget what the previous page logged
    d.get_log("performance")
    d.set_window_size(1280, 1000)
    d.get("file://" + page)
    d.execute_script("return document.readyState")

    for e in d.get_log("browser"):
        if e["level"] in ("SEVERE", "WARNING"):
            problems.append(f"console {e['level']}: {e['message'][:200]}")

    images = d.execute_script(
        "return Array.from(document.images).map(i => [i.complete && i.naturalWidth > 0, i.alt, i.src.slice(0, 40)])")
    if not images:
        problems.append("image: the page has no images")
    for ok, alt, src in images:
        if not ok:
            problems.append(f"image: '{alt}' ({src}...) did not load")

    for e in d.get_log("performance"):
        m = json.loads(e["message"])["message"]
        if m["method"] == "Network.requestWillBeSent":
            url = m["params"]["request"]["url"]
            if re.match(r"(https?|wss?|ftp):", url):
                problems.append(f"network: the page asked for {url}")
    resources = d.execute_script("return performance.getEntriesByType('resource').map(r => r.name)")
    for url in resources:
        if not url.startswith(("data:", "file:")):
            problems.append(f"network: the page loaded {url}")

    # The summary matrix: a row per format and data set, a column per run, counts equal to the JUnit files.
    header = d.execute_script("return Array.from(document.querySelectorAll('table.matrix tr:first-child th'))"
                              ".map(th => th.textContent)")
    rows = d.execute_script("return Array.from(document.querySelectorAll('table.matrix tr')).slice(1).map(tr => "
                            "Array.from(tr.children).map(c => [c.textContent, c.className]))")
    if len(header) != 2 + len(runs):
        problems.append(f"matrix: {len(header) - 2} run columns, {len(runs)} runs")
    want_rows = []
    for r in runs:
        for c in r["result"]["cases"]:
            if matrix_row(c) not in want_rows:
                want_rows.append(matrix_row(c))
    got_rows = [(r[0][0], r[1][0]) for r in rows if len(r) >= 2]
    if sorted(got_rows) != sorted(want_rows):
        problems.append(f"matrix: rows {got_rows}, the cases' formats and data sets are {want_rows}")
    for k, r in enumerate(runs):
        ran = failing = 0
        for row in rows:
            if len(row) != 2 + len(runs):
                problems.append(f"matrix: the row {row[:2]} has {len(row) - 2} run cells")
                break
            text, cls = row[2 + k]
            for n, word in re.findall(r"(\d+) (bit-exact|within bounds|known defect|failed)", text):
                ran += int(n)
                failing += int(n) if word in ("known defect", "failed") else 0
            verdict = next((v for v in VERDICT_WORDS if v in cls.split()), None)
            if verdict and VERDICT_WORDS[verdict] not in text:
                problems.append(f"verdict: a {verdict} cell says '{text}', not its verdict in words")
        want = junit_counts(r["junit"])
        if (ran, failing) != want:
            problems.append(f"matrix: column {k + 1} counts {ran} cases, {failing} failing; its junit.xml "
                            f"{want[0]}, {want[1]}")

    # Failing cases first, each with its stage, its worst pixel and, for a compressed frame, the block.
    text = d.execute_script("return document.body.innerText")
    fail_at = text.find("Failing cases and known defects")
    all_at = text.find("All cases")
    if fail_at < 0 or all_at < 0 or not text.find("Summary") < fail_at < all_at:
        problems.append("order: the summary, then the failing cases, then all cases")
    for k, r in enumerate(runs):
        for c in r["result"]["cases"]:
            if c["verdict"] not in ("failed", "known-defect"):
                continue
            box = d.execute_script(
                "const e = document.getElementById(arguments[0]); return e ? e.innerText : null;",
                "r" + str(k) + "-" + re.sub(r"[^A-Za-z0-9]", "-", c["name"]))
            if box is None:
                problems.append(f"failing case {c['name']} of run {k + 1} has no section")
                continue
            if c["first_stage"] and f"at {c['first_stage']}" not in box:
                problems.append(f"failing case {c['name']}: no first differing stage")
            differing = [s for s in c.get("steps", []) if s.get("diagnosis")]
            if differing and "Worst pixel (" not in box:
                problems.append(f"failing case {c['name']}: no worst pixel")
            if differing and c["frame"]["format"] != "raw":
                if "pvtc block " not in box:
                    problems.append(f"failing case {c['name']}: no pvtc block command")
                if "per-block error" not in box:
                    problems.append(f"failing case {c['name']}: no per-block error map")
    order = d.execute_script("return Array.from(document.querySelectorAll('table.all tr')).slice(1)"
                             ".map(tr => tr.className)")
    severities = [SEVERITY[c] for c in order if c in SEVERITY]
    if severities != sorted(severities, reverse=True):
        problems.append("order: the table of all cases does not list the failing ones first")

    broken = d.execute_script("return Array.from(document.querySelectorAll('a[href^=\"#\"]'))"
                              ".filter(a => !document.getElementById(a.getAttribute('href').slice(1)))"
                              ".map(a => a.getAttribute('href'))")
    for href in broken:
        problems.append(f"link: {href} names no element")

    # Each coloured element, with the text a reader sees for it: a table row's own cells and the cells of the
    # rows above that span down to it (a case's verdict cell spans its steps' rows).
    words = d.execute_script("""
      const out = [];
      for (const e of document.querySelectorAll('.bit-exact, .within-bounds, .known-defect, .failed')) {
        let text = e.innerText;
        if (e.tagName === 'TR') {
          const rows = Array.from(e.parentElement.children);
          for (let i = rows.indexOf(e) - 1; i >= 0; --i)
            for (const c of rows[i].children)
              if (c.rowSpan > rows.indexOf(e) - i) text += ' ' + c.innerText;
        }
        out.push([e.className, text]);
      }
      return out;""")
    for cls, inner in words:
        verdict = next(v for v in VERDICT_WORDS if v in cls.split())
        if not re.search(VERDICT_WORDS[verdict].replace(" ", "[ -]") + "|PASS|FAILURE", inner):
            problems.append(f"verdict: an element of class {verdict} says '{inner[:60]}'")

    for width in (1280, 390):
        d.set_window_size(width, 1000)
        over = d.execute_script("return [document.documentElement.scrollWidth, document.documentElement.clientWidth]")
        if over[0] > over[1] + 1:
            problems.append(f"overflow: {over[0]} px of text in a {over[1]} px wide window at {width} px")
    return problems


def damaged(page, work, name, change):
    text = open(page, encoding="utf-8").read()
    out = os.path.join(work, "damaged-" + name + ".html")
    open(out, "w", encoding="utf-8").write(change(text))
    return out


def without_last_column(html):
    def cut(table):
        return re.sub(r"<(t[hd])[^>]*>(?:(?!<t[hd]).)*?</\1></tr>", "</tr>", table.group(0), flags=re.S)
    return re.sub(r'<table class="matrix">.*?</table>', cut, html, count=1, flags=re.S)


def screenshot(d, page, path, width=1400, height=1000):
    d.set_window_size(width, height)
    d.get("file://" + page)
    d.save_screenshot(path)
    print(f"{path}: {os.path.getsize(path)} bytes")


def main():
    pvtc, faults, fails_list = (os.path.realpath(a) for a in sys.argv[1:4])
    work = tempfile.mkdtemp(prefix="pvtc-browser-")
    try:
        os.chdir(work)
        shutil.copy(fails_list, os.path.basename(fails_list))  # the page names it as given: no path of this machine
        run([pvtc, "conform", "--driver", "llvmpipe", "--report", "llvmpipe"])
        run([pvtc, "conform", "--driver", "softpipe", "--expect", os.path.basename(fails_list), "--report", "softpipe"])
        fault_env = {"PVTC_GL_FAULT": "block-bit", "LD_PRELOAD": faults,
                     "ASAN_OPTIONS": os.environ.get("ASAN_OPTIONS", "") + ":verify_asan_link_order=0"}
        run([pvtc, "conform", "--driver", "llvmpipe", "--report", "fault"], ok=(2,), env=fault_env)
        names = ["llvmpipe", "softpipe", "fault"]
        run([pvtc, "report"] + [n + "/result.json" for n in names] + ["-o", "combined"])
        runs = [{"result": json.load(open(n + "/result.json")), "junit": n + "/junit.xml"} for n in names]
        page = os.path.join(work, "combined", "report.html")
        d = browser(work)
        try:
            problems = check_page(d, page, runs)
            for p in problems:
                print("FAIL:", p)
            if problems:
                sys.exit(1)
            print(f"the combined report of {len(runs)} runs passes every check")
            # The checks catch the damage they are for.
            for name, change, want in (
                    ("image", lambda h: h.replace("data:image/png;base64,iVBOR", "data:image/png;base64,AAAA", 1),
                     "image:"),
                    ("column", without_last_column, "matrix:"),
                    ("network", lambda h: h.replace("<body>", '<body><img alt="remote" src="http://pvtc.invalid/x.png">',
                                                    1), "network:")):
                found = check_page(d, damaged(page, work, name, change), runs)
                if not any(p.startswith(want) for p in found):
                    sys.exit(f"FAIL: a report with a damaged {name} passes the {want} check: {found}")
                print(f"self-check: the damaged {name} is caught ({found[0]})")
            shots = os.environ.get("PVTC_SCREENSHOT_DIR")
            if shots:
                os.makedirs(shots, exist_ok=True)
                screenshot(d, page, os.path.join(shots, "conform-report-fault.png"))
                run([pvtc, "conform", "--driver", "llvmpipe", "--reference-profile", "ideal", "--report", "ideal"],
                    ok=(2,))
                run([pvtc, "report", "llvmpipe/result.json", "softpipe/result.json", "ideal/result.json", "-o",
                     "combined-ideal"])
                screenshot(d, os.path.join(work, "combined-ideal", "report.html"),
                           os.path.join(shots, "conform-report.png"))
        finally:
            d.quit()
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
