"""Listening to a live stream: the stop spotter on every block, utterances cut out and decoded.

:class:`Listener` takes 16 kHz audio blocks as they arrive (from a microphone, or from a test
that plays a stream). Every block goes to the stop spotter at once; a voice activity endpointer
cuts the stream into utterances, and each utterance is decoded on a worker thread, so a "stop"
said while the previous command is still being decoded brakes the robot in the next tick.

:func:`open_microphone` reads a sound card with ``sounddevice`` (extra ``voice``); where there is
no sound card, or no PortAudio (as on CI), it raises :class:`NoAudioDeviceError` saying so.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from executive.errors import SaytreeError
from executive.voice.audio import RATE, Samples
from executive.voice.recognizer import import_pocketsphinx

if TYPE_CHECKING:
    from executive.runtime import CommandHandle
    from executive.voice.commands import VoiceCommands

BLOCK_SECONDS: Final = 0.03  # [s] one endpointer frame


class NoAudioDeviceError(SaytreeError):
    """No microphone can be opened (no sound card, no PortAudio, or the device number is wrong)."""


class Listener:
    """Feeds a live stream to the spotter and the recogniser.

    Args:
        voice: The executive's voice layer.
        source: Who is speaking (``CommandHandle.source``).
        on_command: Called with each command an utterance became (on the decoding thread, or
            on the feeding thread for a stop).
    """

    def __init__(
        self,
        voice: VoiceCommands,
        *,
        source: str = "voice",
        on_command: Callable[[CommandHandle], None] | None = None,
    ) -> None:
        pocketsphinx = import_pocketsphinx()
        self.voice = voice
        self.source = source
        self.on_command = on_command
        self._endpointer = pocketsphinx.Endpointer(window=0.3, ratio=0.9)
        self._frame = self._endpointer.frame_bytes // 2  # [samples]
        self._buffer = np.zeros(0, dtype=np.int16)
        self._speech: list[bytes] = []
        self._utterances: queue.Queue[Samples | None] = queue.Queue()
        self._flushed = threading.Event()
        self._worker = threading.Thread(target=self._decode_loop, name="saytree-decode", daemon=True)
        self._worker.start()
        self.heard: list[CommandHandle] = []

    def feed(self, block: Samples) -> CommandHandle | None:
        """Take the next block (16 kHz mono); return a stop command when the spotter fired in it."""
        stop = self.voice.hear_stop(block, source=self.source)
        if stop is not None:
            self._speech.clear()  # the utterance that held the stop is not also decoded
            self._emit(stop)
        data = np.concatenate([self._buffer, np.asarray(block, dtype=np.int16)])
        end = len(data) - len(data) % self._frame
        for i in range(0, end, self._frame):
            was_speaking = self._endpointer.in_speech
            speech = self._endpointer.process(data[i : i + self._frame].tobytes())
            if speech is not None:
                self._speech.append(speech)
            if was_speaking and not self._endpointer.in_speech and self._speech:
                self._utterances.put(np.frombuffer(b"".join(self._speech), dtype=np.int16))
                self._speech = []
        self._buffer = data[end:]
        return stop

    def flush(self, timeout: float = 30.0) -> None:
        """End the stream: decode what is left and wait for every utterance to be handled."""
        if self._endpointer.in_speech:
            rest = self._endpointer.end_stream(self._buffer.tobytes())
            if rest:
                self._speech.append(rest)
        if self._speech:
            self._utterances.put(np.frombuffer(b"".join(self._speech), dtype=np.int16))
            self._speech = []
        self._buffer = np.zeros(0, dtype=np.int16)
        self._flushed.clear()
        self._utterances.put(None)
        self._flushed.wait(timeout)

    def _decode_loop(self) -> None:
        while True:
            utterance = self._utterances.get()
            if utterance is None:
                self._flushed.set()
                continue
            handle = self.voice.submit_audio(utterance, RATE, source=self.source, spot=False)
            self._emit(handle)

    def _emit(self, handle: CommandHandle) -> None:
        self.heard.append(handle)
        if self.on_command is not None:
            self.on_command(handle)


@contextmanager
def open_microphone(device: int | str | None = None) -> Iterator[queue.Queue[Samples]]:
    """Open a sound card's input at 16 kHz mono; yield a queue of 30 ms blocks as they arrive.

    Raises:
        NoAudioDeviceError: ``sounddevice`` or PortAudio is missing, there is no input device,
            or the device cannot be opened at 16 kHz mono.
    """
    try:
        import sounddevice  # type: ignore[import-untyped]
    except ImportError:
        raise NoAudioDeviceError(
            "listening needs sounddevice: pip install 'saytree[voice]' (and PortAudio: apt-get install libportaudio2)"
        ) from None
    except OSError as exc:  # sounddevice imports, but PortAudio is not there
        raise NoAudioDeviceError(f"no audio system ({exc}): apt-get install libportaudio2") from None
    try:
        devices: Any = sounddevice.query_devices()
        inputs = [d for d in devices if d.get("max_input_channels", 0) > 0]
    except Exception as exc:
        raise NoAudioDeviceError(f"cannot list audio devices: {exc}") from None
    if not inputs:
        raise NoAudioDeviceError(
            "no audio input device (no microphone on this machine); use 'saytree parse --audio FILE.wav'"
        )
    blocks: queue.Queue[Samples] = queue.Queue()

    def callback(data: Any, frames: int, time: Any, status: Any) -> None:
        blocks.put(np.asarray(data[:, 0], dtype=np.int16).copy())

    try:
        stream = sounddevice.InputStream(
            samplerate=RATE,
            channels=1,
            dtype="int16",
            blocksize=round(BLOCK_SECONDS * RATE),
            device=device,
            callback=callback,
        )
    except Exception as exc:
        raise NoAudioDeviceError(f"cannot open audio device {device!r} at 16 kHz mono: {exc}") from None
    with stream:
        yield blocks


def listen(
    *,
    scene: str = "home",
    robot: str = "humanoid",
    record: str | None = None,
    device: int | str | None = None,
    seconds: float | None = None,
    stream: Any = None,
    adaptation: str | None = None,
    save_adaptation: str | None = None,
) -> int:
    """Run the robot on spoken commands from a microphone until Ctrl-C (or ``seconds``).

    The executive ticks at the wall clock's pace in this thread; the microphone's blocks feed
    the spotter and the endpointer between ticks; utterances are decoded on a worker thread.
    ``adaptation`` is a speaker adaptation file (``saytree enroll``) the recogniser decodes with;
    what it learns of the speaker as it goes is saved to ``save_adaptation`` on leaving.

    Raises:
        NoAudioDeviceError: No microphone can be opened.
        AdaptationError: The adaptation file cannot be read.
    """
    import sys
    import time

    from executive.runtime import Executive
    from executive.voice.commands import VoiceCommands, save_learnt
    from executive.voice.recognizer import RecogniserConfig

    out = stream if stream is not None else sys.stdout
    with open_microphone(device) as blocks:
        ex = Executive(scene=scene, robot=robot, record=record)
        ex.on_status(
            lambda h, status, msg: print(
                f"  [{ex.clock.now():7.2f} s] {h.id} {status:<10} {msg}", file=out, flush=True
            )
        )
        ex.voice = VoiceCommands(ex, recogniser=RecogniserConfig(adaptation=adaptation))
        listener = Listener(
            ex.voice, on_command=lambda h: print(f"heard: {h.text!r} ({h.status})", file=out, flush=True)
        )
        print("listening (say a command; 'stop' brakes at once; Ctrl-C leaves)", file=out, flush=True)
        began = time.monotonic()
        try:
            while seconds is None or time.monotonic() - began < seconds:
                while not blocks.empty():
                    listener.feed(blocks.get_nowait())
                ex.tick()
                ahead = ex.clock.now() - (time.monotonic() - began)
                if ahead > 0:
                    time.sleep(ahead)
        except KeyboardInterrupt:
            print("stopping", file=out)
        finally:
            ex.request_stop()
            ex.run_until_idle(timeout=5.0)
            try:
                if save_adaptation is not None:
                    print(save_learnt(ex.voice, save_adaptation), file=out)
            finally:
                ex.close()
    return 0


def record_utterance(*, seconds: float = 5.0, device: int | str | None = None) -> Samples:
    """Record one utterance from the microphone: until the speaker pauses, or ``seconds`` at most.

    Raises:
        NoAudioDeviceError: No microphone can be opened.
    """
    import time

    pocketsphinx = import_pocketsphinx()
    endpointer = pocketsphinx.Endpointer(window=0.3, ratio=0.9)
    frame = endpointer.frame_bytes // 2
    taken: list[Samples] = []
    spoke = False
    with open_microphone(device) as blocks:
        began = time.monotonic()
        pending = np.zeros(0, dtype=np.int16)
        while time.monotonic() - began < seconds:
            try:
                block = blocks.get(timeout=0.1)
            except queue.Empty:
                continue
            taken.append(block)
            pending = np.concatenate([pending, block])
            while len(pending) >= frame:
                endpointer.process(pending[:frame].tobytes())
                pending = pending[frame:]
                spoke = spoke or endpointer.in_speech
                if spoke and not endpointer.in_speech:
                    return np.concatenate(taken)
    return np.concatenate(taken) if taken else np.zeros(0, dtype=np.int16)
