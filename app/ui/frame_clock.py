"""Where a frame of the app goes: the scene pass (the 3D view's render), the idle work (thumbnails drawn and
shader variants warmed, app/ui/warmup.py), the UI build (every view's gui but those), the UI draw (ImGui's
draw lists to GL) and the swap. Read out by View > Frame time in the status line, and by `python -m
app.bench`'s scripted drags (app/bench_app.py).

UI layer: the host calls its marks from hello_imgui's frame callbacks; plain arithmetic otherwise.
"""

from __future__ import annotations

import statistics
import time
from collections import deque
from dataclasses import dataclass, field

PARTS = ("scene", "idle_work", "ui_build", "ui_draw", "swap")
WINDOW = 120  # frames the readout averages over


@dataclass
class FrameClock:
    """Marks along one frame, and the parts of the last WINDOW frames, in seconds."""

    frames: deque[dict[str, float]] = field(default_factory=lambda: deque(maxlen=WINDOW))
    scene: float = 0.0  # the scene pass of this frame, as the viewport reports it (0 when it did not draw)
    idle_work: float = 0.0  # thumbnails and shader warm-up done in this frame, as the host adds them up
    _start: float | None = None
    _built: float = 0.0
    _drawn: float = 0.0

    def start(self) -> None:
        """A frame begins (hello_imgui's pre_new_frame: after the wait for events)."""
        self._start, self.scene, self.idle_work = time.perf_counter(), 0.0, 0.0

    def running(self) -> float:
        """How long the frame in progress has taken so far, in seconds; 0 between frames. Read from any thread
        (the host's signal handling asks it while the GUI thread may be stuck in a frame)."""
        start = self._start
        return 0.0 if start is None else time.perf_counter() - start

    def built(self) -> None:
        """Every view has built its UI (before_imgui_render)."""
        self._built = time.perf_counter()

    def drawn(self) -> None:
        """ImGui's draw lists are drawn (before_swap)."""
        self._drawn = time.perf_counter()

    def swapped(self) -> None:
        """The frame is on screen (after_swap): record its parts."""
        if self._start is None:
            return
        now = time.perf_counter()
        self.frames.append({"scene": self.scene, "idle_work": self.idle_work,
                            "ui_build": max(self._built - self._start - self.scene - self.idle_work, 0.0),
                            "ui_draw": self._drawn - self._built, "swap": now - self._drawn,
                            "frame": now - self._start})
        self._start = None

    def averages(self, last: int | None = None) -> dict[str, float]:
        """The mean of each part and of the whole frame ("frame") over the last `last` frames (all kept).
        Means, not medians: the parts add up to the frame, and frames that skip the scene pass count as
        they are (a median of a mix of frames with and without it is neither)."""
        frames = list(self.frames)[-last:] if last else list(self.frames)
        if not frames:
            return {}
        return {name: statistics.fmean(frame[name] for frame in frames) for name in (*PARTS, "frame")}

    def longest(self, last: int | None = None) -> float:
        """The longest whole frame of the last `last` frames (all kept), in seconds; 0 before any."""
        frames = list(self.frames)[-last:] if last else list(self.frames)
        return max((frame["frame"] for frame in frames), default=0.0)

    def text(self) -> str:
        """The status line's readout: "frame 12.3 ms: scene 8.1 · UI 2.0 · draw 1.2 · swap 1.0 (averages)"."""
        parts = self.averages()
        if not parts:
            return "frame time: no frame measured yet"
        ms = {name: 1000.0 * seconds for name, seconds in parts.items()}
        return (f"frame {ms['frame']:.1f} ms: scene {ms['scene']:.1f} · UI {ms['ui_build']:.1f} · "
                f"draw {ms['ui_draw']:.1f} · swap {ms['swap']:.1f}"
                + (f" · idle work {ms['idle_work']:.1f}" if parts["idle_work"] else "")
                + f" (averages of {len(self.frames)} frames)")
