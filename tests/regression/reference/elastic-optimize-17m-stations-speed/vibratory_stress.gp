set terminal pngcairo size 900,600 font ',11'
set output 'vibratory_stress.png'
set title 'Trailing-edge vibratory stress at the root: optimize-17m-stations-speed at 50 rpm (cf. thesis Fig. 4.11)'
set grid
set xlabel 'wind speed [mph]'
set ylabel 'vibratory stress [psi]'
plot '-' w lp pt 7 lw 2 title 'vawt aeroelastic'
17.8955 702.916
26.8432 1662.56
e
