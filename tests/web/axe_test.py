#!/usr/bin/env python3
"""The site's pages under Deque's axe-core: the index, the glossary and every sample's page, served
as the quick start serves them, each with no accessibility violation.

  axe_test.py WEB_DIR NODE_MODULES"""
import json
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "tools"))
from caselib import finish, report  # noqa: E402
from web_test import serve  # noqa: E402

web_dir, modules = sys.argv[1], sys.argv[2]
if not os.path.isdir(os.path.join(modules, "axe-core")) or not os.path.isdir(web_dir):
    print("skipped: no build-web/site or no web/node_modules/axe-core (scripts/quickstart.sh web)")
    sys.exit(77)
pages = ["index.html", "glossary.html"] + sorted(f for f in os.listdir(web_dir) if f[:2].isdigit() and
                                                 f.endswith(".html"))
server = serve(web_dir)
out = os.path.join(tempfile.mkdtemp(prefix="bl-axe-"), "axe.json")
r = subprocess.run(["node", os.path.join(here, "axe_audit.js"), modules,
                    f"http://127.0.0.1:{server.server_address[1]}", out, *pages],
                   capture_output=True, text=True, timeout=600)
server.shutdown()
if r.returncode != 0:
    report(False, f"the audit failed: {r.stderr.strip()[:600]}")
    finish()
found = json.load(open(out))
for page in pages:
    violations = found.get(page)
    report(violations == [], f"{page}: no axe-core violation: {json.dumps(violations)[:800]}")
finish()
