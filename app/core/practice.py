"""One round of challenges being played (the Challenges view's state, UI-free): Check, a hint after a wrong try,
the answer with why after the second, points and stars, and each answered challenge kept as a line of the
results file (app/core/challenges.py: result_line; config folder's results.jsonl).

Pure core: must not import moderngl, glfw or imgui_bundle.
"""

from __future__ import annotations

import datetime
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from app.core import challenges
from app.core.challenges import Challenge, ChallengeSet, Pictures, Verdict
from app.core.files import atomic_write_bytes

Feedback = Literal["", "correct", "hint", "answer"]
RESULTS_FILE = "results.jsonl"


@dataclass
class Practice:
    """A round of `challenge_set`'s level `level` drawn from `seed`. `record` gets each answered challenge's
    results line (the view appends it to the results file)."""

    challenge_set: ChallengeSet
    level: int
    seed: int
    challenges: list[Challenge]
    record: Callable[[str], None] | None = None
    index: int = 0
    tries: int = 0  # wrong tries at the current challenge so far, and the right one once it is right
    earned: list[int] = field(default_factory=list)  # points of each finished challenge
    feedback: Feedback = ""
    message: str = ""  # the hint, or the answer with why
    delta_e: float | None = None  # match: the last Check's score

    @classmethod
    def start(cls, challenge_set: ChallengeSet, level: int, seed: int,
              record: Callable[[str], None] | None = None) -> Practice:
        return cls(challenge_set, level, seed, challenges.draw_round(challenge_set, level, seed), record)

    @property
    def current(self) -> Challenge | None:
        return self.challenges[self.index] if self.index < len(self.challenges) else None

    @property
    def finished(self) -> bool:
        """The current challenge is over: answered right, or its answer shown."""
        return self.feedback in ("correct", "answer")

    @property
    def done(self) -> bool:
        """Every challenge of the round is over."""
        return len(self.earned) == len(self.challenges)

    @property
    def score(self) -> int:
        return sum(self.earned)

    @property
    def max_score(self) -> int:
        return challenges.POINTS_FIRST_TRY * len(self.challenges)

    @property
    def stars(self) -> int:
        return challenges.stars(self.score, self.max_score)

    def submit(self, answer: object, pictures: Pictures | None = None) -> Verdict | None:
        """Check `answer` (nothing once the challenge is over): right earns its points; a first wrong try gives
        the hint, a second the answer with why."""
        challenge = self.current
        if challenge is None or self.finished:
            return None
        verdict = challenges.check(challenge, answer, pictures)
        self.tries += 1
        self.delta_e = verdict.delta_e
        if verdict.correct:
            self.feedback, self.message = "correct", ""
            self._finish(challenges.points(self.tries))
        elif self.tries == 1:
            self.feedback, self.message = "hint", challenges.hint(challenge, answer)
        else:
            self.feedback, self.message = "answer", challenges.why(challenge)
            self._finish(0)
        return verdict

    def _finish(self, points: int) -> None:
        self.earned.append(points)
        challenge = self.current
        assert challenge is not None
        if self.record is not None:
            when = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
            self.record(challenges.result_line(when, self.challenge_set.id, self.level, self.seed, challenge.id,
                                               self.tries, points))

    def next(self) -> None:
        """On to the next challenge (after this one is over)."""
        if self.finished and self.index < len(self.challenges):
            self.index += 1
            self.tries, self.feedback, self.message, self.delta_e = 0, "", "", None


def append_result(path: Path, line: str) -> None:
    """Add one results line to the file (made if missing). The file is rewritten whole, atomically: a crash
    leaves the old file or the new one, never half a line."""
    try:
        old = path.read_bytes()
    except FileNotFoundError:
        old = b""
    if old and not old.endswith(b"\n"):
        old += b"\n"
    atomic_write_bytes(path, old + line.encode("utf-8"))


def best_stars(rows: list[dict[str, object]], challenge_set: ChallengeSet) -> dict[int, int]:
    """The most stars of a whole round of each level, from the results file's rows."""
    rounds: dict[tuple[int, int], list[int]] = {}
    for row in rows:
        if row.get("set") != challenge_set.id:
            continue
        try:
            key = (int(row["level"]), int(row["seed"]))  # type: ignore[call-overload]
            rounds.setdefault(key, []).append(int(row["score"]))  # type: ignore[call-overload]
        except (TypeError, ValueError, KeyError):
            continue
    best: dict[int, int] = {}
    for (level, _seed), scores in rounds.items():
        if 1 <= level <= len(challenge_set.levels) and len(scores) >= challenge_set.levels[level - 1].count:
            count = challenge_set.levels[level - 1].count
            got = challenges.stars(sum(scores[-count:]), challenges.POINTS_FIRST_TRY * count)
            best[level] = max(best.get(level, 0), got)
    return best
