model: serial2
trajectory: {kind: fourier, duration: 2, harmonics: 2}
limits: {q_lower: -1, q_upper: 1}
solver: {starts: 2, seed: 3, threads: 1}
output: {rate_hz: 50}
