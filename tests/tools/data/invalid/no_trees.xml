<root BTCPP_format="4">
</root>
