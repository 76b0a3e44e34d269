# Campbell diagram of sandia-17m-shell (gnuplot <staging>/campbell.gp)
set terminal pngcairo size 1000,700 font ',11'
set output 'campbell.png'
set title 'Campbell diagram: sandia-17m-shell'
set xlabel 'rotor speed [rpm]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right
set xrange [0:60]
set yrange [0:8.15109]
set arrow from 50.6,0 to 50.6,8.15109 nohead dt 2 lw 2 lc rgb 'black'
set label 'operating 50.6 rpm' at 50.6,7.76295 offset 0.5,0
plot 1*x/60 w l dt 3 lc rgb 'gray40' title '1P...6P', 2*x/60 w l dt 3 lc rgb 'gray40' notitle, 3*x/60 w l dt 3 lc rgb 'gray40' notitle, 4*x/60 w l dt 3 lc rgb 'gray40' notitle, 5*x/60 w l dt 3 lc rgb 'gray40' notitle, 6*x/60 w l dt 3 lc rgb 'gray40' notitle, '-' w lp pt 7 ps 0.4 lw 2 title 'mode 1 (flatwise antisymmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 2 (edgewise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 3 (flatwise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 4 (edgewise antisymmetric)'
0 1.86465
20 1.9112
40 2.04271
60 2.23971
e
0 3.6614
20 3.6603
40 3.65955
60 3.66315
e
0 4.60085
20 4.67281
40 4.87889
60 5.1962
e
0 7.54168
20 7.56169
40 7.63441
60 7.76295
e
