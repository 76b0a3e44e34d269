# Campbell diagram of sandia-17m-shell (gnuplot /tmp/tmp.vPK7D8aFVP/out/modal-sandia-17m-shell/.staging-4929/campbell.gp)
set terminal pngcairo size 1000,700 font ',11'
set output 'campbell.png'
set title 'Campbell diagram: sandia-17m-shell'
set xlabel 'rotor speed [rpm]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right
set xrange [0:60]
set yrange [0:6.32548]
set arrow from 50.6,0 to 50.6,6.32548 nohead dt 2 lw 2 lc rgb 'black'
set label 'operating 50.6 rpm' at 50.6,6.02426 offset 0.5,0
plot 1*x/60 w l dt 3 lc rgb 'gray40' title '1P...6P', 2*x/60 w l dt 3 lc rgb 'gray40' notitle, 3*x/60 w l dt 3 lc rgb 'gray40' notitle, 4*x/60 w l dt 3 lc rgb 'gray40' notitle, 5*x/60 w l dt 3 lc rgb 'gray40' notitle, 6*x/60 w l dt 3 lc rgb 'gray40' notitle, '-' w lp pt 7 ps 0.4 lw 2 title 'mode 1 (flatwise antisymmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 2 (edgewise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 3 (flatwise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 4 (edgewise antisymmetric)'
0 1.86419
20 1.90941
40 2.03675
60 2.22635
e
0 2.42572
20 2.42849
40 2.43718
60 2.4524
e
0 4.59997
20 4.66871
40 4.86702
60 5.17455
e
0 5.71202
20 5.74726
40 5.85216
60 6.02426
e
