set terminal pngcairo size 900,600 font ',11'
set output 'power_curve.png'
set title 'Power curve: vdart3-variable-re at 429.718 rpm'
set xlabel 'tip-speed ratio R Omega / U [-]'
set ylabel 'CP (last revolution) [-]'
set grid
plot '-' w lp pt 7 lw 2 title 'vawt free-vortex model'
3 0.204115
4.5 0.586273
e
