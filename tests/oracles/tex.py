"""Compiling the report's LaTeX to PDF with whatever TeX engine the machine has.

Not an oracle: a helper of the tests that compile the derived LaTeX
(``tests/integration/test_report.py`` checks its behaviour: a PDF when an
engine exists, nothing — and nothing left behind — when none does).  The
report itself never compiles: its files are the same on every machine, with
or without a TeX engine.
"""

from __future__ import annotations

from pathlib import Path

#: TeX engines tried, in order, for derivations.pdf.
TEX_ENGINES = ("latexmk", "pdflatex", "lualatex", "xelatex", "tectonic")


def compile_pdf(tex: Path) -> Path | None:
    """Compile ``tex`` next to itself with the first TeX engine found; None if there is none.

    The run happens in a temporary directory and the PDF is moved into place, so a
    failed or interrupted compilation leaves nothing behind.
    """
    import shutil
    import subprocess
    import tempfile

    engine = next((e for e in TEX_ENGINES if shutil.which(e)), None)
    if engine is None:
        return None
    args = {
        "latexmk": ["latexmk", "-pdf", "-interaction=nonstopmode", "-quiet"],
        "tectonic": ["tectonic"],
    }.get(engine, [engine, "-interaction=nonstopmode"])
    with tempfile.TemporaryDirectory() as work:
        src = Path(work) / tex.name
        shutil.copyfile(tex, src)
        subprocess.run([*args, src.name], cwd=work, check=True, capture_output=True, timeout=600)
        pdf = src.with_suffix(".pdf")
        target = tex.with_suffix(".pdf")
        shutil.move(str(pdf), str(target.with_name(f".{target.name}.tmp")))
        target.with_name(f".{target.name}.tmp").replace(target)
    return target
