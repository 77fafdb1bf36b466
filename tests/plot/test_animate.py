"""animate: mp4 files with the expected frame count (checked with ffprobe)."""
import os
import shutil
import subprocess
import unittest

import numpy as np

import support
from dustflow_plot import cli, open_trajectories
from dustflow_plot.animate import frame_times


def ffprobe_frames(path):
    r = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                        "-show_entries", "stream=nb_read_frames,width,height,codec_name",
                        "-of", "default=noprint_wrappers=1", path],
                       capture_output=True, text=True, check=True, timeout=60)
    info = dict(line.split("=", 1) for line in r.stdout.split())
    return int(info["nb_read_frames"]), int(info["width"]), int(info["height"]), info["codec_name"]


@unittest.skipUnless(shutil.which("ffmpeg") and shutil.which("ffprobe"),
                     "ffmpeg/ffprobe not installed (scripts/setup.sh installs them)")
class AnimateTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = support.Sample.get()

    def test_frame_times(self):
        run = open_trajectories(self.s.run)
        np.testing.assert_allclose(frame_times([run]), np.arange(0, support.T_END + 1, 1.0))
        np.testing.assert_allclose(frame_times([run], cadence=7.5), np.arange(0, 60.1, 7.5))
        np.testing.assert_allclose(frame_times([run], t_start=10, t_end=20), np.arange(10, 21.0))

    def animate(self, *args):
        out = self.s.path(f"anim_{args[0]}.mp4")
        rc = cli.main(["animate", *args, "-o", out, "--dpi", "60"])
        self.assertEqual(rc, 0)
        self.assertEqual([f for f in os.listdir(self.s.out) if ".tmp-" in f], [])  # renamed whole
        return ffprobe_frames(out)

    def test_paths_at_a_cadence(self):
        n, w, h, codec = self.animate("paths", self.s.run, self.s.variant, "--cadence", "6",
                                      "--inset")
        self.assertEqual(n, 11)                 # 0, 6, ..., 60 d
        self.assertEqual((w, h), (384, 288))    # 6.4 x 4.8 in at 60 dpi
        self.assertEqual(codec, "h264")

    def test_long_title_inside_the_frame(self):
        title = ("Herbig Ae inner rim, radiation pressure with the non-radial component of the "
                 "grey radiative-equilibrium field (P3 Fig. 1, dashed lines)")
        for view in ("paths", "timeline"):
            args = cli.build_parser().parse_args(
                ["animate", view, self.s.run, "--title", title, "--dpi", "60"])
            args.size = (6.4, 4.8)
            fig = cli.make_figure(view, args, t=10.0)
            fig.canvas.draw()
            fig.set_layout_engine("none")      # as write_mp4 freezes it
            fig.dustflow_update(50.0)
            fig.canvas.draw()
            bb = fig.dustflow_axes["main"].title.get_window_extent()
            self.assertGreaterEqual(bb.x0, 2.0, f"{view}: title clipped at the left edge")
            self.assertLessEqual(bb.x1, fig.bbox.width - 2.0,
                                 f"{view}: title clipped at the right edge")
            import matplotlib.pyplot as plt
            plt.close(fig)

    def test_timeline_one_frame_per_output_time(self):
        n, *_ = self.animate("timeline", self.s.run, "--t-end", "15", "--every", "5")
        self.assertEqual(n, 16)                 # outputs every day, 0..15 d

    def test_cells(self):
        n, *_ = self.animate("cells", self.s.cells_run, "--cadence", "10")
        self.assertEqual(n, 7)

    def test_snapshots(self):
        n, w, h, _ = self.animate("snapshots", self.s.run, "--mhd", self.s.mhd,
                                  "--cadence", "12", "--density-map")
        self.assertEqual(n, 6)
        self.assertEqual((w % 2, h % 2), (0, 0))


if __name__ == "__main__":
    unittest.main()
