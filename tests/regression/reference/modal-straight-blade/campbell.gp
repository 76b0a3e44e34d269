# Campbell diagram of straight-blade (gnuplot <staging>/campbell.gp)
set terminal pngcairo size 1000,700 font ',11'
set output 'campbell.png'
set title 'Campbell diagram: straight-blade'
set xlabel 'rotor speed [rpm]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right
set xrange [0:60]
set yrange [0:18.0412]
set arrow from 60,0 to 60,18.0412 nohead dt 2 lw 2 lc rgb 'black'
set label 'operating 60 rpm' at 60,17.1821 offset 0.5,0
plot 1*x/60 w l dt 3 lc rgb 'gray40' title '1P...6P', 2*x/60 w l dt 3 lc rgb 'gray40' notitle, 3*x/60 w l dt 3 lc rgb 'gray40' notitle, 4*x/60 w l dt 3 lc rgb 'gray40' notitle, 5*x/60 w l dt 3 lc rgb 'gray40' notitle, 6*x/60 w l dt 3 lc rgb 'gray40' notitle, '-' w lp pt 7 ps 0.4 lw 2 title 'mode 1 (flatwise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 2 (edgewise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 3 (flatwise antisymmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 4 (flatwise symmetric)'
0 3.19005
20 3.1497
40 3.03343
60 2.85277
e
0 6.36326
20 6.40072
40 6.50809
60 6.67311
e
0 8.78698
20 8.7721
40 8.72772
60 8.65459
e
0 17.1821
20 17.1745
40 17.1514
60 17.1132
e
