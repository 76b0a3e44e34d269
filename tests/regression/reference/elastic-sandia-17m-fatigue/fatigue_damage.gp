set terminal pngcairo size 900,600 font ',11'
set output 'fatigue_damage.png'
set title 'Fatigue damage per year by wind bin: sandia-17m'
set grid
set xlabel 'wind speed [m/s]'
set ylabel 'Miner damage per year [-]'
set logscale y
set key outside right
plot '-' w lp pt 7 lw 2 title 'root_te', '-' w lp pt 7 lw 2 title 's0.5_te'
8 1.50646e-11
12 9.40864e-08
e
8 1.0334e-20
12 1.21037e-17
e
