# Minimal Sphinx configuration for USER-PLANTCELL's pages (doc/src, LAMMPS .rst conventions), so
# that they are built and checked outside LAMMPS's own documentation:
#
#   sphinx-build -W -b html -c doc -D plantcell_lammps_doc=<lammps tree>/doc/src doc/src build/doc
#
# (Debian's python3-sphinx; the CTest test docs:sphinx runs exactly this, tests/check_docs.py).
# References to LAMMPS's own pages (:doc:`fix sph <fix_sph>`) resolve to the online LAMMPS manual
# when the page exists in the given LAMMPS tree's doc/src, and are warnings (errors with -W)
# otherwise, as are our own broken references. The `LAMMPS` code-block language is highlighted
# by the small lexer below (LAMMPS's manual has its own).
import os
import re

from pygments.lexer import RegexLexer, bygroups
from pygments.token import Comment, Keyword, Name, Number, String, Text, Whitespace

project = "USER-PLANTCELL"
author = "the USER-PLANTCELL developers"
root_doc = "index"
extensions = ["sphinx.ext.mathjax"]
exclude_patterns = []
html_theme = "alabaster"
html_static_path = []
# every page must be reachable and every reference must resolve
nitpicky = True
LAMMPS_MANUAL = "https://docs.lammps.org/"


class LammpsLexer(RegexLexer):
    """LAMMPS input lines: the command word, comments, variables, numbers, quoted strings."""
    name = "LAMMPS"
    aliases = ["LAMMPS", "lammps"]
    tokens = {
        "root": [
            (r"\s*#.*?$", Comment),
            (r"^(\s*)([a-z][\w/]*)", bygroups(Whitespace, Keyword)),
            (r"\$\{[^}]*\}|\$\([^)]*\)|\$\w|\b[vcf]_\w+(\[\d+\])?", Name.Variable),
            (r'"[^"]*"|\'[^\']*\'', String),
            (r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\b", Number),
            (r"&\s*$", Text),
            (r"\s+", Whitespace),
            (r"\S", Text),
        ]
    }


def lammps_pages(app):
    """Page names of the LAMMPS manual from the tree given as plantcell_lammps_doc."""
    doc = app.config.plantcell_lammps_doc
    if not doc:
        return set()
    if not os.path.isdir(doc):
        raise RuntimeError(f"plantcell_lammps_doc={doc} is not a folder")
    return {f[:-4] for f in os.listdir(doc) if f.endswith(".rst")}


def resolve_lammps_doc(app, env, node, contnode):
    """A :doc: reference that is not one of ours but a page of the LAMMPS manual."""
    if node.get("reftype") != "doc":
        return None
    target = node["reftarget"]
    if target in env.found_docs or target not in app.plantcell_lammps_pages:
        return None
    from docutils import nodes
    ref = nodes.reference("", "", internal=False, refuri=LAMMPS_MANUAL + target + ".html")
    ref += contnode
    return ref


def setup(app):
    app.add_config_value("plantcell_lammps_doc", os.environ.get("PLANTCELL_LAMMPS_DOC", ""), "env")
    app.add_lexer("LAMMPS", LammpsLexer)
    app.connect("builder-inited", lambda a: setattr(a, "plantcell_lammps_pages", lammps_pages(a)))
    app.connect("missing-reference", resolve_lammps_doc)
    return {"parallel_read_safe": True}
