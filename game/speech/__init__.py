"""Speech for the face: espeak-ng synthesis with phoneme timing, PocketSphinx alignment, viseme timelines."""
