"""Spoken commands: recognition that parses right, wrong actions, decoding speed, stop latency (JSON).

Commands are entries of tests/data/commands.yaml on ``home`` and ``office`` (one command each,
without earlier context, vision or holdings), sampled with a fixed seed. Each is rendered by
espeak-ng in every voice of ``--voices``, clean and with white noise at ``--snr`` dB, and heard
by the recogniser of :mod:`executive.voice` with the scene's command language. For each:

- ``same_steps``: the recognised text parses (a fresh ``CommandParser`` on the scene) to the same
  status and steps as the typed text, whatever the confidence (a message to say is compared with
  its contractions written out: "tell bob dinner's ready" and "… dinner is ready" are the same
  words aloud);
- ``acted_right`` / ``acted_wrong``: the hypothesis was sure (its confidence reached the
  threshold, or the N-best list agreed on its meaning: ``RecogniserConfig.agreement``), so the
  robot would act, and the parse was the same / different (a different parse that is ``ok`` with
  steps: the robot would do something that was not asked). ``asked``: not sure, "Did you say …?".
- ``rtf``: decoding time over audio time, summed over the utterances (wall clock, one thread;
  other processes on the machine slow it); ``rtf_cpu`` the same in the decoding thread's CPU time.

The stop keyword: "stop" and "halt" in each voice, spoken after a command in the same stream
(the spotter is fed 20 ms blocks as they would arrive), clean and noisy. ``latency_ms`` is from
the end of the word (its last sample above 1 % of full scale) to the block in which the spotter
fired, plus one control tick (10 ms at 100 Hz) for the brake to start: the STOP branch runs in the
tick after the stop is submitted. ``detected`` is the spotter's share; a stop it misses is still
acted on when the utterance ends and the recogniser hears it (a stop is never asked back):
``missed_then_heard_by_recogniser`` counts those. ``false_stops`` counts non-stop commands in which
the spotter fired.

``--source spoken`` measures on tests/data/spoken_heldout.yaml instead: 160 commands written from
the scene files and the policy alone, as people say them (numbers in words). It was never used
to tune the recogniser's settings; it was read once for the kinds of phrasing the language model
lacked (openers said together, a manner said first, a place in its room, a stop said with "robot"
or "please"), which the generator now makes. ``--source spoken2`` measures on
tests/data/spoken_heldout_2.yaml, 153 more written the same way after that (160, less the 7 the
first set also has); it too was later read for the phrasings the generator lacked ("do you know
where … is", "off the counter", "one and a half"), and the N-best agreement was chosen on it
and on heldout.yaml. ``--source spoken3`` measures on tests/data/spoken_heldout_3.yaml, 160
written the same way after that and never read: the held-out measure of the recogniser as it is.
``--source spoken4`` measures on tests/data/spoken_heldout_4.yaml, 160 more written the same way
once speaker adaptation was built, and never read. The first two sets were then read again for
what the language still lacked (the policy's refused verbs, "tell alice the kettle is on", "when
he comes in"). ``--source spoken5`` measures on tests/data/spoken_heldout_5.yaml, 160 more
written the same way before that, and never read but for the commands the benchmark printed as
acted on wrongly.

``--enroll N`` adapts the recogniser to each voice first, as ``saytree enroll`` does, from N
prompts of the scenes' own commands (:func:`~executive.voice.adapt.prompts`, half from each
scene, none of them a measured command), rendered in the same voice and, for the noisy
condition, with noise at the same SNR (other seeds): the speaker enrolls in the room the robot
works in. ``--enroll-clean`` enrolls on clean prompts for the noisy condition too. An adapted
recogniser's hypotheses are acted on by its own thresholds (``RecogniserConfig.adapted``).
``--learn`` instead starts each voice and condition from the model as it ships and learns as the
voice layer does (``RecogniserConfig.learn_every``): from each utterance it was sure of, and
each one a person would say yes to when asked back (its parse gives the typed steps), in the
order the commands are said; ``same_steps_once_learnt`` is the share heard as typed after the
first adaptation.

``--calibrate`` runs the same measures on tests/data/heldout.yaml instead (commands written apart
from the parser) and prints, for a range of thresholds, the share acted on wrongly and asked: the
shipped threshold (``RecogniserConfig.threshold``) was chosen there, not on the benchmark's set;
``agreement_sweep`` does the same for the N-best agreement and its confidence floor.
``--calibrate-spotter`` sweeps each stop keyword's detection threshold on heldout.yaml's commands
(the keyword after a command, and the commands alone for false stops, clean and noisy); the
spotter's shipped thresholds (``SpotterConfig.keywords``) were chosen there.

For a quick look while iterating, ``--per-scene 20`` (40 commands) takes about a third of the
full run's time; the rows carry each utterance's N-best rank (0: the decoder's best path).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import random
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from executive.language import CommandParser  # noqa: E402
from executive.voice.adapt import Adaptation, Enrollment, Learner, prompts  # noqa: E402
from executive.voice.audio import RATE, add_noise, render, silence  # noqa: E402
from executive.voice.commands import says_stop  # noqa: E402
from executive.voice.recognizer import Hypothesis, Recogniser, RecogniserConfig, acts_on  # noqa: E402
from executive.voice.spotter import SpotterConfig, StopSpotter  # noqa: E402
from primitives.world import Scene  # noqa: E402
from primitives.yamlio import load_yaml  # noqa: E402

SCENES = ("home", "office")
SOURCES = {
    "commands": "commands.yaml",
    "heldout": "heldout.yaml",
    "spoken": "spoken_heldout.yaml",
    "spoken2": "spoken_heldout_2.yaml",
    "spoken3": "spoken_heldout_3.yaml",
    "spoken4": "spoken_heldout_4.yaml",
    "spoken5": "spoken_heldout_5.yaml",
}
"""Command sets under tests/data: the parser's corpus, its held-out set, and five sets of spoken
commands written from the scene files alone (the first two read for what the language model
missed; the last three never read but for the commands printed as acted on wrongly)."""
TICK = 0.01  # [s] one control period at 100 Hz


def commands(path: Path, per_scene: int, seed: int) -> list[tuple[str, str]]:
    """(scene, text) pairs: single commands on home and office, sampled with a fixed seed."""
    entries = load_yaml(path.read_text(encoding="utf-8")) or []
    by_scene: dict[str, list[str]] = {s: [] for s in SCENES}
    for entry in entries:
        scene = entry.get("scene", "home")
        if scene not in by_scene or entry.get("context") or entry.get("vision") or entry.get("held"):
            continue
        text = str(entry["text"])
        if len(text.split()) > 14 or text in by_scene[scene]:
            continue
        by_scene[scene].append(text)
    rng = random.Random(seed)
    out: list[tuple[str, str]] = []
    for scene in SCENES:
        texts = by_scene[scene]
        out += [(scene, t) for t in rng.sample(texts, min(per_scene, len(texts)))]
    return out


CONTRACTIONS = (
    ("can't", "can not"),
    ("won't", "will not"),
    ("n't", " not"),
    ("'s", " is"),
    ("'re", " are"),
    ("'m", " am"),
    ("'ll", " will"),
    ("'ve", " have"),
    ("'d", " would"),
)


def outcome(scene: Scene, text: str) -> tuple[str, list[dict[str, Any]]]:
    """The status and steps of the typed or the heard text, a message to say as it is heard.

    A message's contractions are written out ("tell bob dinner's ready" says "dinner is ready"):
    said aloud, the two are the same words, and the recogniser cannot tell which was written.
    """
    result = CommandParser(scene.copy()).parse(text)
    return result.status, [_as_said(s.to_dict()) for s in result.steps]


def _as_said(step: dict[str, Any]) -> dict[str, Any]:
    if step.get("action") == "speak" and isinstance(step.get("text"), str):
        said = step["text"].lower()
        for short, long in CONTRACTIONS:
            said = said.replace(short, long)
        step = {**step, "text": " ".join(said.split())}
    if isinstance(step.get("steps"), list):
        step = {**step, "steps": [_as_said(s) for s in step["steps"]]}
    return step


def voiced_end(samples: np.ndarray) -> int:
    loud = np.nonzero(np.abs(samples.astype(np.int32)) > 327)[0]
    return int(loud[-1]) + 1 if loud.size else len(samples)


def hear(
    items: list[tuple[str, str]],
    voices: list[str],
    snr: float | None,
    config: RecogniserConfig,
    spotter_config: SpotterConfig,
    enroll: int = 0,
    enroll_snr: float | None = None,
    learn: bool = False,
) -> list[dict[str, Any]]:
    """Each utterance decoded by the recogniser, and run past the spotter as submit_audio does.

    With ``enroll``, the recogniser is first adapted to each voice (:func:`adapt_to`), from
    prompts at ``enroll_snr`` (None: clean). With ``learn``, it learns as the voice layer does
    (``RecogniserConfig.learn_every``), from each utterance it was sure of and each one a person
    would say yes to when asked back (its parse gives the typed steps), in the order said.
    """
    rows: list[dict[str, Any]] = []
    recognisers = {name: Recogniser(Scene.builtin(name), config=config) for name in SCENES}
    scenes = {name: Scene.builtin(name) for name in SCENES}
    spotter = StopSpotter(spotter_config)
    stop = {name: outcome(scene, "stop") for name, scene in scenes.items()}
    for voice in voices:
        if enroll:
            adapt_to(recognisers, voice, enroll_snr, enroll, {text for _, text in items})
        learner = None
        if learn:
            for recogniser in recognisers.values():
                recogniser.adapt(None)
            every = config.learn_every or 10
            learner = Learner(recognisers[SCENES[0]], every=every, keep=config.learn_from)
        for n, (scene_name, text) in enumerate(items):
            audio = render(text, voice=voice)
            if snr is not None:
                audio = add_noise(audio, snr, seed=n)
            cpu = time.thread_time()
            hyp_adapted = recognisers[scene_name].adaptation is not None
            hyp: Hypothesis = recognisers[scene_name].recognise(audio)
            cpu = time.thread_time() - cpu
            typed = outcome(scenes[scene_name], text)
            heard = outcome(scenes[scene_name], hyp.text) if hyp.text else ("unsupported", [])
            spotted = bool(spotter.hear(audio))  # first, as VoiceCommands.submit_audio hears it
            adaptations = learner.adaptations if learner is not None else 0
            if learner is not None and hyp.text and (hyp.sure or heard == typed):
                learner.enrollment.recogniser = recognisers[scene_name]
                adaptation = learner.learn(audio, hyp.heard)
                if adaptation is not None:
                    for recogniser in recognisers.values():
                        recogniser.adapt(adaptation)
            rows.append(
                {
                    "scene": scene_name,
                    "voice": voice,
                    "text": text,
                    "heard": hyp.text,
                    "confidence": hyp.confidence,
                    "agreement": hyp.agreement,
                    "adapted": hyp_adapted,
                    "adaptations": adaptations,
                    "rank": hyp.rank,
                    "warp": hyp.warp,
                    "same": heard == typed,
                    "harmful": heard != typed and heard[0] == "ok" and bool(heard[1]),
                    "spotted": spotted,
                    "stop": typed == stop[scene_name],
                    "duration": hyp.duration,
                    "decode": hyp.decode_time,
                    "cpu": cpu,
                }
            )
    return rows


def adapt_to(
    recognisers: dict[str, Recogniser], voice: str, snr: float | None, count: int, measured: set[str]
) -> Adaptation:
    """Adapt every scene's recogniser to a voice, as ``saytree enroll`` would, and return the adaptation.

    ``count`` enrollment prompts (:func:`~executive.voice.adapt.prompts`, half from each scene,
    none of them a measured command) are rendered in the voice, with noise at ``snr`` (other
    seeds than the measured utterances'): the speaker enrolls in the room the robot works in.
    """
    enrollment = Enrollment(recognisers[SCENES[0]])
    k = 0
    for index, name in enumerate(SCENES):
        share = count // len(SCENES) + (index < count % len(SCENES))
        enrollment.recogniser = recognisers[name]
        for text in [
            p for p in prompts(Scene.builtin(name), share + len(measured), seed=1) if p not in measured
        ][:share]:
            audio = render(text, voice=voice)
            if snr is not None:
                audio = add_noise(audio, snr, seed=10_000 + k)
            enrollment.add(audio, text)
            k += 1
    adaptation = enrollment.estimate()
    for recogniser in recognisers.values():
        recogniser.adapt(adaptation)
    return adaptation


def _share(flags: list[bool]) -> float | None:
    return round(sum(flags) / len(flags), 4) if flags else None


def deciding(row: dict[str, Any], config: RecogniserConfig) -> RecogniserConfig:
    """The settings a row's hypothesis is acted on by: the adapted ones when its model was adapted."""
    return config.adapted() if row.get("adapted") else config


def summary(rows: list[dict[str, Any]], config: RecogniserConfig) -> dict[str, Any]:
    """The shares of the rows heard as typed, acted on and asked back, as ``config`` decides."""
    count = len(rows)

    def sure(r: dict[str, Any]) -> bool:
        return bool(r["heard"]) and acts_on(r["confidence"], r["agreement"], deciding(r, config))

    acted = [r for r in rows if sure(r)]
    return {
        "utterances": count,
        "same_steps": round(sum(r["same"] for r in rows) / count, 4),
        "acted_right": round(sum(r["same"] for r in acted) / count, 4),
        "acted_wrong": round(sum(r["harmful"] for r in acted) / count, 4),
        "asked": round((count - len(acted)) / count, 4),
        "asked_though_right": round(sum(r["same"] and not sure(r) for r in rows) / count, 4),
        "rtf": round(sum(r["decode"] for r in rows) / sum(r["duration"] for r in rows), 4),
        "same_steps_once_learnt": _share([r["same"] for r in rows if r.get("adaptations")]),
        "rtf_cpu": round(sum(r["cpu"] for r in rows) / sum(r["duration"] for r in rows), 4),
        "per_voice_same_steps": {
            v: round(statistics.mean(r["same"] for r in rows if r["voice"] == v), 4)
            for v in sorted({r["voice"] for r in rows})
        },
        "per_voice_median_warp": {
            v: statistics.median(r["warp"] for r in rows if r["voice"] == v)
            for v in sorted({r["voice"] for r in rows})
        },
        # What the robot does with the utterance (Executive.submit_audio): a spotted stop brakes,
        # and a command heard with it is only asked back; otherwise the recogniser's text is acted
        # on or asked back.
        "through_submit_audio": {
            "acted_right": round(
                sum(r["stop"] if r["spotted"] else r["same"] and sure(r) for r in rows) / count,
                4,
            ),
            "acted_wrong": round(
                sum(not r["spotted"] and r["harmful"] and sure(r) for r in rows) / count,
                4,
            ),
            "stopped_instead": round(sum(r["spotted"] and not r["stop"] for r in rows) / count, 4),
        },
    }


def stop_latency(
    items: list[tuple[str, str]], voices: list[str], snrs: list[float | None], spotter_config: SpotterConfig
) -> dict[str, Any]:
    spotter = StopSpotter(spotter_config)
    recogniser = Recogniser(Scene.builtin("home"))
    latencies: list[float] = []
    missed = 0
    caught_later = 0  # missed by the spotter, heard by the recogniser once the utterance ended
    trials = 0
    false_stops = 0
    others = [t for _, t in items if "stop" not in t.lower() and "halt" not in t.lower()][:40]
    for voice in voices:
        for snr in snrs:
            for k, word in enumerate(("stop", "halt", "stop", "halt")):
                before = render(others[k % len(others)], voice=voice)
                spoken = render(word, voice=voice)
                stream = np.concatenate([before, silence(0.3), spoken, silence(0.6)])
                if snr is not None:
                    stream = add_noise(stream, snr, seed=k)
                end = (len(before) + round(0.3 * RATE) + voiced_end(spoken)) / RATE
                spotter.reset()
                spots = spotter.feed(stream)
                trials += 1
                hits = [s for s in spots if s.at >= (len(before) + round(0.3 * RATE)) / RATE]
                if not hits:
                    missed += 1
                    said = spoken if snr is None else add_noise(spoken, snr, seed=k)
                    caught_later += says_stop(recogniser.recognise(said))
                    continue
                latencies.append(max(0.0, hits[0].at - end) + TICK)
            for n, text in enumerate(others):
                audio = render(text, voice=voice)
                if snr is not None:
                    audio = add_noise(audio, snr, seed=n)
                false_stops += bool(spotter.hear(audio))
    ms = sorted(1000 * v for v in latencies)
    return {
        "trials": trials,
        "detected": round((trials - missed) / trials, 4),
        "missed_then_heard_by_recogniser": caught_later,
        "latency_ms_median": round(statistics.median(ms), 1) if ms else None,
        "latency_ms_p95": round(ms[min(len(ms) - 1, int(0.95 * len(ms)))], 1) if ms else None,
        "latency_ms_max": round(ms[-1], 1) if ms else None,
        "false_stops": false_stops,
        "non_stop_utterances": len(others) * len(voices) * len(snrs),
    }


def spotter_sweep(
    items: list[tuple[str, str]],
    voices: list[str],
    snrs: list[float | None],
    thresholds: list[float],
    base: SpotterConfig,
) -> dict[str, Any]:
    """Each keyword alone at each threshold: its share detected after a command, and false stops."""
    others = [t for _, t in items if "stop" not in t.lower() and "halt" not in t.lower()][:40]
    cache: dict[tuple[str, str], np.ndarray] = {}

    def said(text: str, voice: str) -> np.ndarray:
        if (text, voice) not in cache:
            cache[(text, voice)] = render(text, voice=voice)
        return cache[(text, voice)]

    out: dict[str, Any] = {}
    for word, _ in SpotterConfig().keywords:
        out[word] = {}
        for threshold in thresholds:
            spotter = StopSpotter(dataclasses.replace(base, keywords=((word, threshold),)))
            trials = detected = false = 0
            for voice in voices:
                for snr in snrs:
                    for k in range(10):
                        before = said(others[(3 * k) % len(others)], voice)
                        stream = np.concatenate([before, silence(0.3), said(word, voice), silence(0.6)])
                        if snr is not None:
                            stream = add_noise(stream, snr, seed=k)
                        spotter.reset()
                        start = (len(before) + round(0.3 * RATE)) / RATE
                        detected += any(s.at >= start for s in spotter.feed(stream))
                        trials += 1
                    for n, text in enumerate(others):
                        audio = said(text, voice)
                        if snr is not None:
                            audio = add_noise(audio, snr, seed=n)
                        false += bool(spotter.hear(audio))
            out[word][f"{threshold:g}"] = {
                "detected": round(detected / trials, 4),
                "false_stops": round(false / (len(others) * len(voices) * len(snrs)), 4),
            }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-scene", type=int, default=60, help="commands per scene (default 60)")
    parser.add_argument(
        "--voices", default="en-us,en-us+f2", help="espeak-ng voices, or flite:NAME ones, comma-separated"
    )
    parser.add_argument("--snr", type=float, default=10.0, help="noisy condition [dB] (default 10)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--calibrate", action="store_true", help="measure on heldout.yaml and sweep thresholds"
    )
    parser.add_argument(
        "--calibrate-spotter", action="store_true", help="sweep the stop keywords' thresholds on heldout.yaml"
    )
    parser.add_argument(
        "--thresholds",
        default="1e-40,1e-30,1e-25,1e-20,1e-15,1e-10,1e-5,1e-2",
        help="spotter thresholds swept",
    )
    parser.add_argument(
        "--spotter-floor",
        default="",
        help="the spotter's noise floor [dBFS], or 'none' (default: the shipped one)",
    )
    parser.add_argument("--nbest", type=int, help="N-best hypotheses read (0: the best path only)")
    parser.add_argument("--threshold", type=float, help="the confidence threshold")
    parser.add_argument(
        "--agreement", default="", help="the N-best agreement that acts below the threshold ('none': never)"
    )
    parser.add_argument("--discount", type=float, help="the language model's back-off share")
    parser.add_argument("--language-weight", type=float, help="the decoder's language weight")
    parser.add_argument("--topn", type=int, help="Gaussians scored per mixture and frame")
    parser.add_argument(
        "--pitch-reference",
        default="",
        help="pitch [Hz] above which a voice is normalised, or 'none' (default: the shipped one)",
    )
    parser.add_argument(
        "--source",
        choices=sorted(SOURCES),
        help="the commands: the parser's corpus (default), its held-out set (default with --calibrate), "
        "or the spoken held-out sets (spoken, spoken2, spoken3, spoken4, spoken5)",
    )
    parser.add_argument(
        "--enroll",
        type=int,
        default=0,
        metavar="N",
        help="adapt the recogniser to each voice first, from N enrollment prompts in the same noise (saytree enroll)",
    )
    parser.add_argument(
        "--enroll-clean",
        action="store_true",
        help="with --enroll: enroll on clean prompts also for the noisy condition",
    )
    parser.add_argument(
        "--learn", action="store_true", help="learn from the utterances as they come, as the voice layer does"
    )
    parser.add_argument("--out", help="also write the JSON report to this file")
    args = parser.parse_args(argv)
    if args.enroll and args.learn:
        parser.error("--learn starts from the model as it ships: give it without --enroll")
    voices = [v for v in args.voices.split(",") if v]
    name = args.source or ("heldout" if args.calibrate or args.calibrate_spotter else "commands")
    source = ROOT / "tests" / "data" / SOURCES[name]
    items = commands(source, args.per_scene, args.seed)
    floor = None if args.spotter_floor.lower() in ("none", "") else float(args.spotter_floor)
    base = SpotterConfig() if args.spotter_floor == "" else SpotterConfig(noise_floor=floor)
    if args.calibrate_spotter:
        thresholds = [float(t) for t in args.thresholds.split(",")]
        sweep = spotter_sweep(items, voices, [None, args.snr], thresholds, base)
        print(json.dumps({"source": source.name, "voices": voices, "sweep": sweep}, indent=2))
        return 0
    overrides = {
        "nbest": args.nbest,
        "language_weight": args.language_weight,
        "discount": args.discount,
        "threshold": args.threshold,
        "topn": args.topn,
    }
    config = RecogniserConfig(**{k: v for k, v in overrides.items() if v is not None})
    if args.agreement:
        agreement = None if args.agreement.lower() == "none" else float(args.agreement)
        config = dataclasses.replace(config, agreement=agreement)
    if args.pitch_reference:
        reference = None if args.pitch_reference.lower() == "none" else float(args.pitch_reference)
        config = dataclasses.replace(config, pitch_reference=reference)
    began = time.perf_counter()
    clean = hear(items, voices, None, config, base, args.enroll, learn=args.learn)
    noisy = hear(
        items,
        voices,
        args.snr,
        config,
        base,
        args.enroll,
        None if args.enroll_clean else args.snr,
        args.learn,
    )
    report: dict[str, Any] = {
        "commands": len(items),
        "source": source.name,
        "scenes": list(SCENES),
        "voices": voices,
        "threshold": config.threshold,
        "adapted_threshold": config.adapted_threshold,
        "adapted_agreement_floor": config.adapted_agreement_floor,
        "agreement": config.agreement,
        "agreement_floor": config.agreement_floor,
        "nbest": config.nbest,
        "language_weight": config.language_weight,
        "discount": config.discount,
        "topn": config.topn,
        "pitch_reference": config.pitch_reference,
        "enrolled": args.enroll,
        "enrolled_clean": args.enroll_clean,
        "learnt": args.learn,
        "clean": summary(clean, config),
        f"snr_{args.snr:g}db": summary(noisy, config),
    }
    if args.calibrate:
        report["sweep"] = {
            f"{t:.2f}": {"clean": summary(clean, swept), "noisy": summary(noisy, swept)}
            for t in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 0.92, 0.95, 0.97)
            for swept in [dataclasses.replace(config, threshold=t, adapted_threshold=t, agreement=None)]
        }
        report["agreement_sweep"] = {
            f"{a}/{f}": {"clean": summary(clean, swept), "noisy": summary(noisy, swept)}
            for a in (0.6, 0.7, 0.8, 0.9, 1.0)
            for f in (0.5, 0.6, 0.7, 0.8)
            for swept in [
                dataclasses.replace(config, agreement=a, agreement_floor=f, adapted_agreement_floor=f)
            ]
        }
        report["rows"] = clean + noisy
    else:
        report["stop"] = stop_latency(items, voices, [None, args.snr], base)
        report["stop"]["noise_floor"] = base.noise_floor
        report["acted_wrong"] = [
            {k: r[k] for k in ("scene", "voice", "text", "heard", "confidence", "agreement")}
            for r in (clean + noisy)
            if r["harmful"] and r["heard"] and acts_on(r["confidence"], r["agreement"], deciding(r, config))
        ]
        report["examples_wrong"] = [
            {k: r[k] for k in ("scene", "voice", "text", "heard", "confidence")}
            for r in (clean + noisy)
            if not r["same"]
        ][:15]
    report["wall_s"] = round(time.perf_counter() - began, 1)
    report["load_average"] = [round(x, 2) for x in os.getloadavg()]
    text = json.dumps(report, indent=2)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
