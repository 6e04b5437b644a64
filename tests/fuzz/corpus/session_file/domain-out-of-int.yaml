session: t
dds: {vendor: fastdds, domain: 1e300, network: loopback}
rates: {}
crews:
  - id: a
    boat: 2x
    seats:
      - {name: X, height_m: 1.8, mass_kg: 80, rate_spm: 32}
      - {name: Y, source: line, line: "127.0.0.1:7101"}
opponents:
  - {id: p, kind: pace, split_500m_s: 110}
  - {id: m, kind: model, boat: 1x, seats: [{name: Z}]}
races:
  - {id: r, distance_m: 500, lanes: [a, p, m]}
