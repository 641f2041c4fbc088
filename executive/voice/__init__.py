"""Spoken commands: offline speech recognition constrained by the scene's own vocabulary.

``Executive.submit_audio(samples, rate)`` hears one utterance (:class:`VoiceCommands`): an
always-on keyword spotter brakes on "stop" or "halt" (:mod:`.spotter`), PocketSphinx decodes the
rest against a language model generated from the parser's verbs and the scene's words
(:mod:`.grammar`, :mod:`.recognizer`), and a hypothesis that is not sure (its confidence below
the threshold, and the N-best list not agreeing on what it means) is asked back ("Did you say
…?") instead of acted on. :mod:`.audio` reads and converts WAV files and
renders speech with espeak-ng for tests; :mod:`.listen` reads a microphone.

The recogniser is the optional extra ``voice`` (``pocketsphinx``, ``sounddevice``); nothing
here is imported until it is used.
"""

from robot_models.lazy import lazy_exports

_EXPORTS = {
    "AudioError": "executive.voice.audio",
    "CommandLanguage": "executive.voice.grammar",
    "Hypothesis": "executive.voice.recognizer",
    "Recogniser": "executive.voice.recognizer",
    "RecogniserConfig": "executive.voice.recognizer",
    "RecogniserUnavailableError": "executive.voice.recognizer",
    "Spot": "executive.voice.spotter",
    "SpotterConfig": "executive.voice.spotter",
    "StopSpotter": "executive.voice.spotter",
    "VoiceCommands": "executive.voice.commands",
    "language_for": "executive.voice.grammar",
    "read_wav": "executive.voice.audio",
    "render": "executive.voice.audio",
}

__all__ = [
    "AudioError",
    "CommandLanguage",
    "Hypothesis",
    "Recogniser",
    "RecogniserConfig",
    "RecogniserUnavailableError",
    "Spot",
    "SpotterConfig",
    "StopSpotter",
    "VoiceCommands",
    "language_for",
    "read_wav",
    "render",
]


__getattr__ = lazy_exports(__name__, _EXPORTS)
