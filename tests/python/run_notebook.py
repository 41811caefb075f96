"""Executes a notebook headless (nbclient, the python3 kernel) in its own
folder, as CI runs docs/notebooks/tour.ipynb; exit 1 with the failing cell's
error if a cell raises, and a check that the committed file has no outputs.

    python3 tests/python/run_notebook.py docs/notebooks/tour.ipynb [EXECUTED.ipynb]

With a second path, the executed notebook (with its outputs) is written
there, to look at; the committed one stays without outputs.
"""

import os
import sys

import nbclient
import nbformat


def main(path, executed=None):
    notebook = nbformat.read(path, as_version=4)
    with_outputs = [i for i, cell in enumerate(notebook.cells)
                    if cell.cell_type == "code" and (cell.outputs or cell.execution_count)]
    if with_outputs:
        print("%s: cells %s are committed with outputs; clear them (Cell > All Output > Clear)"
              % (path, with_outputs), file=sys.stderr)
        return 1
    client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": os.path.dirname(path)}})
    try:
        client.execute()
    except nbclient.exceptions.CellExecutionError as error:
        print("%s: %s" % (path, error), file=sys.stderr)
        return 1
    images = sum(1 for cell in notebook.cells if cell.cell_type == "code"
                 for output in cell.outputs if "image/png" in output.get("data", {}))
    print("%s: %d cells ran, %d figures" % (path, len(notebook.cells), images))
    if executed:
        nbformat.write(notebook, executed)
    return 0


if __name__ == "__main__":
    sys.exit(main(os.path.abspath(sys.argv[1]), *sys.argv[2:3]))
