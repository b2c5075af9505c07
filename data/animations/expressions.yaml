# Neutral → joy → surprise → anger → neutral: the README's animation (docs/images/expressions.gif), made with
#   mimika render --animate data/animations/expressions.yaml --out docs/images/expressions.gif --size 320x320
# and the example timeline of docs/export.md (`mimika export --animate` turns it into glTF morph animation).
fps: 12
interpolation: ease-in-out
keys:
  - {time: 0.0, face: {}}
  - {time: 0.7, face: {joy: 1.0}}
  - {time: 1.4, face: {joy: 1.0}}
  - {time: 2.1, face: {surprise: 1.0}}
  - {time: 2.8, face: {surprise: 1.0}}
  - {time: 3.5, face: {anger: 1.0}}
  - {time: 4.2, face: {anger: 1.0}}
  - {time: 5.0, face: {}}
