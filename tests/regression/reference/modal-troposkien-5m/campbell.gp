# Campbell diagram of troposkien-5m (gnuplot /tmp/tmp.vPK7D8aFVP/out/modal-troposkien-5m/.staging-5112/campbell.gp)
set terminal pngcairo size 1000,700 font ',11'
set output 'campbell.png'
set title 'Campbell diagram: troposkien-5m'
set xlabel 'rotor speed [rpm]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right
set xrange [0:90]
set yrange [0:13.5034]
set arrow from 90,0 to 90,13.5034 nohead dt 2 lw 2 lc rgb 'black'
set label 'operating 90 rpm' at 90,12.8604 offset 0.5,0
plot 1*x/60 w l dt 3 lc rgb 'gray40' title '1P...6P', 2*x/60 w l dt 3 lc rgb 'gray40' notitle, 3*x/60 w l dt 3 lc rgb 'gray40' notitle, 4*x/60 w l dt 3 lc rgb 'gray40' notitle, 5*x/60 w l dt 3 lc rgb 'gray40' notitle, 6*x/60 w l dt 3 lc rgb 'gray40' notitle, '-' w lp pt 7 ps 0.4 lw 2 title 'mode 1 (flatwise antisymmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 2 (edgewise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 3 (flatwise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 4 (edgewise antisymmetric)'
0 3.73691
20 3.76348
40 3.84175
60 3.96768
e
0 4.75977
20 4.76233
40 4.77001
60 4.78279
e
0 8.56783
20 8.6062
40 8.72009
60 8.90593
e
0 12.7159
20 12.7319
40 12.7799
60 12.8604
e
