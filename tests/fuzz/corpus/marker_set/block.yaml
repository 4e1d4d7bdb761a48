units: m
markers:
  - name: RASI
    link: pelvis
    offset: [0.12, 0.0, 0.08]
    weight: 10
    fixed: false
  - name: "L ASIS"
    link: pelvis
    offset: [-0.12, 0.0, 0.08]
