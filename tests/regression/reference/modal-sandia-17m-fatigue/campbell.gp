# Campbell diagram of sandia-17m (gnuplot <staging>/campbell.gp)
set terminal pngcairo size 1000,700 font ',11'
set output 'campbell.png'
set title 'Campbell diagram: sandia-17m'
set xlabel 'rotor speed [rpm]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right
set xrange [0:60]
set yrange [0:5.24609]
set arrow from 50.6,0 to 50.6,5.24609 nohead dt 2 lw 2 lc rgb 'black'
set label 'operating 50.6 rpm' at 50.6,4.99628 offset 0.5,0
plot 1*x/60 w l dt 3 lc rgb 'gray40' title '1P...6P', 2*x/60 w l dt 3 lc rgb 'gray40' notitle, 3*x/60 w l dt 3 lc rgb 'gray40' notitle, 4*x/60 w l dt 3 lc rgb 'gray40' notitle, 5*x/60 w l dt 3 lc rgb 'gray40' notitle, 6*x/60 w l dt 3 lc rgb 'gray40' notitle, '-' w lp pt 7 ps 0.4 lw 2 title 'mode 1 (flatwise antisymmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 2 (edgewise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 3 (flatwise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 4 (flatwise antisymmetric)'
0 1.09571
20 1.17309
40 1.37251
60 1.63527
e
0 2.27046
20 2.26763
40 2.26977
60 2.283
e
0 2.70703
20 2.82915
40 3.15367
60 3.60783
e
0 4.51592
20 4.62225
40 4.78212
60 4.99628
e
