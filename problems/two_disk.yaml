# Two-disk rotor of Friswell, Penny, Garvey and Lees, "Dynamics of Rotating Machines"
# (Cambridge, 2010), Example 5.9.1: a 1.5 m long solid steel shaft of 50 mm diameter, modelled
# with 6 Timoshenko elements, carrying two rigid steel disks and running on two isotropic,
# undamped bearings of 1 MN/m at its ends. A modal-analysis / Campbell-diagram benchmark: no
# magnetic bearings and no backup bearings, so `touchdown modes` and `info` are its uses.
#
# Disks are given by geometry; the loader computes mass = rho*pi/4*(od^2 - id^2)*width,
# Ip = m/8*(od^2 + id^2), Id = m/16*(od^2 + id^2) + m*width^2/12:
#   D1: 32.590 kg, Ip 0.32956 kg m^2, Id 0.17809 kg m^2
#   D2: 51.525 kg, Ip 0.80508 kg m^2, Id 0.42358 kg m^2
# Shaft: 7810*pi/4*0.05^2*1.5 = 23.00 kg; whole rotor 107.1 kg, 1.5 m, 7 nodes.
name: friswell-5-9-1
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}   # steel: Pa, Pa, kg/m^3
  shaft:
    - {length: 1.5, od: 0.05, id: 0.0, elements: 6}   # nodes every 0.25 m
  disks:
    D1: {at: 0.5, od: 0.28, id: 0.05, width: 0.07}    # bore = shaft diameter
    D2: {at: 1.0, od: 0.35, id: 0.05, width: 0.07}
supports:                                           # N/m, no damping
  S1: {at: 0.0, kxx: 1e6, kyy: 1e6}
  S2: {at: 1.5, kxx: 1e6, kyy: 1e6}
speed_rpm: 0
