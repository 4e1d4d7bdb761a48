# Marker set: offsets in the link frame.
units: mm
markers:
  - {name: R.Heel, link: calcn_r, offset: [-10, 20, 5.5], weight: 1, fixed: true}
  - {name: R.Toe.Tip, link: calcn_r, offset: [180, 0, 1e1], weight: 0.5, fixed: false}
