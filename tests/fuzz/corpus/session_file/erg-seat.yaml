session: t
dds: {vendor: fastdds, domain: 7, network: loopback}
rates: {}
crews:
  - id: a
    boat: 2x
    seats:
      - {name: X, height_m: 1.8, mass_kg: 80, rate_spm: 32}
      - {name: Y, source: erg, erg: {input: stdin, profile: p, impulses_per_rev: 3e9}}
opponents:
  - {id: p, kind: pace, split_500m_s: 110}
  - {id: m, kind: model, boat: 1x, seats: [{name: Z}]}
races:
  - {id: r, distance_m: 500, lanes: [a, p, m]}
