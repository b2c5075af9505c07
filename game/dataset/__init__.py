"""``mimika dataset``'s machinery: sampling plausible AU combinations, render workers, the resumable run.

The command and its options are in ``game.commands.dataset``.
"""
