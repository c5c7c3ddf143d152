<Map>
  <Line x1="1" y1="1" x2="5" y2="1" x1="9"/>
</Map>
