"""planet_paraview_moon.py in ParaView's GUI connected to a pvserver
(`paraview --server-url=cs://HOST:PORT --script=THIS --exit`, which passes no
arguments): PLANETSHADING_PLUGIN, PLANETSHADING_IMAGE, PLANETSHADING_THRESHOLD
(the remote-render threshold in MB: 0 renders on the server) and
PLANETSHADING_TESTING_DIR (this folder) come from the environment."""
import os
import runpy
import sys

here = os.environ["PLANETSHADING_TESTING_DIR"]
sys.argv = [os.path.join(here, "planet_paraview_moon.py"), "--connected",
            "--plugin", os.environ["PLANETSHADING_PLUGIN"],
            "--image", os.environ["PLANETSHADING_IMAGE"],
            "--threshold", os.environ.get("PLANETSHADING_THRESHOLD", "20")]
runpy.run_path(sys.argv[0], run_name="__main__")
