# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin carries the help pages that a panel's "?" button shows.

  python3 TestRBFKNNPluginHelp.py --xml RBFKNN.xml --qch RBFKNN.qch --plugin RBFKNN.so

ParaView's "?" (pqHelpReaction::showProxyHelp) looks, in every registered help
namespace N, for the page qthelp://N/<N up to its first dot>/<group>.<proxy>.html,
and falls back to ParaView's own help when no namespace has it. The plugin's pages
come from the .qch that paraview_add_plugin compiles from the server-manager XML and
embeds, base64-encoded, in the plugin. This test opens the .qch (an SQLite database;
each page zlib-compressed behind a 4-byte length, as Qt's qCompress stores it) and
checks that every proxy of the XML has its page there, titled by its label, with every
documented property in its table and the proxy's own text; then that the plugin
binary holds the whole .qch. Clicking cannot be tested; this is what the click finds.
"""
import argparse
import base64
import re
import sqlite3
import sys
import xml.etree.ElementTree as ET
import zlib


def proxies(xml_path):
    """[(group, name, label, [documented property names], first words of its text)]."""
    out = []
    for group in ET.parse(xml_path).getroot().iter("ProxyGroup"):
        for proxy in group:
            if "name" not in proxy.attrib:
                continue
            documented = [p.get("name") for p in proxy
                          if p.get("name") and p.find("Documentation") is not None
                          and p.get("panel_visibility") != "never"]
            doc = proxy.find("Documentation")
            text = " ".join((doc.text or "").split()) if doc is not None else ""
            out.append((group.get("name"), proxy.get("name"), proxy.get("label"), documented,
                        " ".join(text.split()[:6])))
    return out


def pages(qch_path):
    """(namespace, folder, {file name: html}) of a Qt compressed help file."""
    db = sqlite3.connect(qch_path)
    namespaces = [row[0] for row in db.execute("SELECT Name FROM NamespaceTable")]
    folders = [row[0] for row in db.execute("SELECT Name FROM FolderTable")]
    if len(namespaces) != 1 or len(folders) != 1:
        raise RuntimeError(f"{qch_path}: namespaces {namespaces}, folders {folders}")
    files = {}
    for name, data in db.execute("SELECT n.Name, d.Data FROM FileNameTable n "
                                 "JOIN FileDataTable d ON d.Id = n.FileId"):
        if name:
            files[name] = zlib.decompress(bytes(data)[4:]).decode("utf-8")
    return namespaces[0], folders[0], files


def embedded(qch_path, plugin_path):
    """Whether the plugin holds the .qch's base64 text (ProcessXML cuts it into chunks)."""
    wanted = base64.b64encode(open(qch_path, "rb").read())
    runs = set(re.findall(rb"[A-Za-z0-9+/=]{64,}", open(plugin_path, "rb").read()))
    done = 0
    while done < len(wanted):
        fits = [len(run) for run in runs if wanted.startswith(run, done)]
        if not fits:
            return False
        done += max(fits)
    return True


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--xml", required=True)
    parser.add_argument("--qch", required=True)
    parser.add_argument("--plugin", required=True)
    args = parser.parse_args()
    namespace, folder, files = pages(args.qch)
    failures = []
    # showProxyHelp's folder is QFileInfo(namespace).baseName(): up to the first dot.
    if folder != namespace.split(".")[0]:
        failures.append(f"folder {folder!r} is not {namespace!r} up to its first dot")
    checked = 0
    for group, name, label, documented, words in proxies(args.xml):
        page = f"{group}.{name}.html"
        html = files.get(page)
        if html is None:
            failures.append(f"{label}: no page {page} in {sorted(files)}")
            continue
        flat = " ".join(html.split())
        if f"<title>{label}</title>" not in flat:
            failures.append(f"{page}: not titled {label!r}")
        if words and words not in flat:
            failures.append(f"{page}: no proxy text {words!r}")
        for prop in documented:
            if f"<th>{prop}</th>" not in flat:
                failures.append(f"{page}: no row for {prop}")
        checked += 1
    if not embedded(args.qch, args.plugin):
        failures.append(f"{args.plugin} does not embed {args.qch}")
    for failure in failures:
        print("FAIL:", failure)
    print(f"help pages: {checked} proxies in {namespace}, embedded: {not failures}")
    print(f"{1 if not failures else 0} passed, {1 if failures else 0} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
