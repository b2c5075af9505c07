"""``mimika dataset``'s machinery: sampling faces, views and lights; identities from the head generator; the 68
landmarks and mask classes as data; render workers with their label passes; the resumable run; COCO output.

The command and its options are in ``game.commands.dataset``; the labels are documented in docs/datasets.md.
"""
