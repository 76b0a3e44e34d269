# Campbell diagram of troposkien-5m (gnuplot <staging>/campbell.gp)
set terminal pngcairo size 1000,700 font ',11'
set output 'campbell.png'
set title 'Campbell diagram: troposkien-5m'
set xlabel 'rotor speed [rpm]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right
set xrange [0:90]
set yrange [0:15.0568]
set arrow from 90,0 to 90,15.0568 nohead dt 2 lw 2 lc rgb 'black'
set label 'operating 90 rpm' at 90,14.3398 offset 0.5,0
plot 1*x/60 w l dt 3 lc rgb 'gray40' title '1P...6P', 2*x/60 w l dt 3 lc rgb 'gray40' notitle, 3*x/60 w l dt 3 lc rgb 'gray40' notitle, 4*x/60 w l dt 3 lc rgb 'gray40' notitle, 5*x/60 w l dt 3 lc rgb 'gray40' notitle, 6*x/60 w l dt 3 lc rgb 'gray40' notitle, '-' w lp pt 7 ps 0.4 lw 2 title 'mode 1 (flatwise antisymmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 2 (edgewise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 3 (flatwise symmetric)', '-' w lp pt 7 ps 0.4 lw 2 title 'mode 4 (edgewise antisymmetric)'
0 3.73707
20 3.76396
40 3.84321
60 3.97084
e
0 5.56042
20 5.56257
40 5.56906
60 5.57997
e
0 8.56835
20 8.60706
40 8.72195
60 8.9094
e
0 14.2352
20 14.245
40 14.2779
60 14.3398
e
