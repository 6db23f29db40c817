"""Hydra's command-line override parser, made linear in the length of a list.

Hydra 1.3's ``OverridesVisitor.visitListContainer`` fetches the i-th element with
``ctx.element(i)``, which ANTLR answers by scanning the children from the first: a literal
list of n values costs O(n^2) (4096 strains: 16 s per parse, and Hydra parses twice). The
replacement visits the same elements in one pass and returns the same values
(tests/test_grids.py compares the two and counts the scans). Applied when
:mod:`warpcrack.config` is imported, so that the CLI, the compose API and the launchers'
workers all parse with it.
"""

from __future__ import annotations


def _visit_list_container(self, ctx) -> list:
    from hydra.grammar.gen.OverrideParser import OverrideParser

    return [self.visitElement(element) for element in ctx.getTypedRuleContexts(OverrideParser.ElementContext)]


def make_list_parsing_linear() -> None:
    """Install the one-pass list visitor in Hydra's override parser (idempotent)."""
    from hydra.core.override_parser.overrides_visitor import HydraOverrideVisitor

    HydraOverrideVisitor.visitListContainer = _visit_list_container
